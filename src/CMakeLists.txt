add_library(creepdem
  creepdem/particles/spatial_order.cpp
  creepdem/contact/neighbour_list.cpp
  creepdem/contact/forces.cpp
  creepdem/contact/wall_neighbours.cpp
  creepdem/laws/rate_process_batch.cpp
  creepdem/walls/servo.cpp
  creepdem/integrate/integrator.cpp
  creepdem/simulation/system.cpp
  creepdem/measure/measurements.cpp
  creepdem/protocol/sample_generation.cpp
  creepdem/protocol/stage.cpp
  creepdem/protocol/run.cpp
  creepdem/io/parameters.cpp
  creepdem/io/scenario.cpp
  creepdem/io/atomic_file.cpp
  creepdem/io/sphere_file.cpp
  creepdem/io/timeseries.cpp
  creepdem/io/progress.cpp
  creepdem/io/contact_file.cpp
  creepdem/analysis/creep_rate.cpp
)
target_include_directories(creepdem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(creepdem PUBLIC fmt::fmt OpenMP::OpenMP_CXX PRIVATE tomlplusplus::tomlplusplus creepdem_warnings)
target_compile_definitions(creepdem PUBLIC CREEPDEM_VERSION="${PROJECT_VERSION}")
# Neither errno from math functions nor floating-point exception flags are ever read. Without
# them sqrt inlines, dead math vanishes, and branch-free selects can vectorise (the slider's
# batch loop). No value changes: these flags permit no reassociation or other value-changing
# rewrite (unlike -ffast-math).
# -ffp-contract=off: no fused multiply-add unless written, so the vector clones of the slider
# batch (AVX-512 brings FMA) round exactly as the baseline build does (g++ contracts by default).
target_compile_options(creepdem PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
