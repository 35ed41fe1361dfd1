# The framework, one target per layer. Dependencies run one way, down this list; each layer
# links the one below it PUBLIC, so a layer's headers can use everything beneath and nothing
# above (the include folders of higher layers are not on its path).
#   core      registry, parameters, diagnostics, node model, assembly, solver interface, plugin ABI
#   scenario  the YAML reader and $-expressions; studies register their own sections with it
#   analysis  modal analysis: clusters, zero modes, canonical basis, completeness
#   output    the CSV, VTU, JSON and .npy writers and the result directory
#   render    figures (Cairo, giflib) and the gallery
#   studies   one run, sweeps and the driven response
#   cli       the chladni program (framework/cli)
# The framework names no concrete component or backend.
foreach(layer core scenario analysis output render studies)
  add_subdirectory(${layer})
endforeach()
