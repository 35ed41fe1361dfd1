#pragma once
// anchor_spring: springs from chosen nodes to fixed points (ground).
#include "chladni/registry.hpp"

namespace chladni {
ComponentEntry anchor_spring_entry();
}
