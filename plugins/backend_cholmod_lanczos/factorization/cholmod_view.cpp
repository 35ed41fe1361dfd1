#include "backend_cholmod_lanczos/factorization/cholmod_view.hpp"

#include <cholmod.h>

namespace chladni::cholmod_lanczos {

std::optional<SupernodalFactor> supernodal_view(const cholmod_factor_struct* f) {
  if (!f || !f->is_super || !f->is_ll || f->itype != CHOLMOD_INT || f->xtype != CHOLMOD_REAL ||
      f->dtype != CHOLMOD_DOUBLE)
    return std::nullopt;
  SupernodalFactor v;
  v.n = static_cast<int>(f->n);
  v.nsuper = f->nsuper;
  v.super = static_cast<const int*>(f->super);
  v.pi = static_cast<const int*>(f->pi);
  v.px = static_cast<const int*>(f->px);
  v.s = static_cast<const int*>(f->s);
  v.x = static_cast<const double*>(f->x);
  v.perm = static_cast<const int*>(f->Perm);
  return v;
}

}  // namespace chladni::cholmod_lanczos
