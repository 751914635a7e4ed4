set(creepdem_sources
  creepdem/particles/spatial_order.cpp
  creepdem/contact/neighbour_list.cpp
  creepdem/contact/forces.cpp
  creepdem/contact/pair_sweep.cpp
  creepdem/contact/row_partition.cpp
  creepdem/contact/wall_forces.cpp
  creepdem/platform/avx2_records.cpp
  creepdem/platform/avx512_records.cpp
  creepdem/contact/lane_copy.cpp
  creepdem/contact/pair_notes.cpp
  creepdem/contact/wall_neighbours.cpp
  creepdem/laws/rate_process_lanes.cpp
  creepdem/walls/servo.cpp
  creepdem/integrate/integrator.cpp
  creepdem/simulation/system.cpp
  creepdem/io/system_state.cpp
  creepdem/measure/measurements.cpp
  creepdem/protocol/sample_generation.cpp
  creepdem/protocol/acceleration.cpp
  creepdem/protocol/health.cpp
  creepdem/protocol/stage.cpp
  creepdem/protocol/run.cpp
  creepdem/protocol/run_log.cpp
  creepdem/protocol/stage_tables.cpp
  creepdem/protocol/system_setup.cpp
  creepdem/protocol/checkpoint.cpp
  creepdem/io/parameters.cpp
  creepdem/io/scenario.cpp
  creepdem/io/atomic_file.cpp
  creepdem/io/folder_lock.cpp
  creepdem/io/sphere_file.cpp
  creepdem/io/schedule_file.cpp
  creepdem/io/text_fields.cpp
  creepdem/io/timeseries.cpp
  creepdem/io/progress.cpp
  creepdem/io/contact_file.cpp
  creepdem/io/paraview.cpp
  creepdem/io/sweep_file.cpp
  creepdem/protocol/sweep.cpp
  creepdem/analysis/creep_rate.cpp
)

# The library, and where the Python module is built a position-independent copy of it for the
# module (the executables keep the static library as it was: no interposable calls).
function(creepdem_library name)
  add_library(${name} STATIC ${creepdem_sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC fmt::fmt OpenMP::OpenMP_CXX PRIVATE tomlplusplus::tomlplusplus ZLIB::ZLIB creepdem_warnings)
  target_compile_definitions(${name} PUBLIC CREEPDEM_VERSION="${PROJECT_VERSION}")
# Neither errno from math functions nor floating-point exception flags are ever read. Without
# them sqrt inlines, dead math vanishes, and branch-free selects can vectorise (the slider's
# batch loop). No value changes: these flags permit no reassociation or other value-changing
# rewrite (unlike -ffast-math).
# -ffp-contract=off: no fused multiply-add unless written, so the vector clones of the slider
# batch (AVX-512 brings FMA) round exactly as the baseline build does (g++ contracts by default).
# -falign-functions=64 -falign-loops=64: every function and loop starts a cache line, so the
# hot loops sit the same way in the instruction cache whatever code comes before them, so that
# unrelated changes (a benchmark's setup code) do not move the engine benchmarks. Padding only:
# no instruction and no result changes.
  target_compile_options(${name} PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off
                                          -falign-functions=64 -falign-loops=64)
endfunction()
creepdem_library(creepdem)
if(CREEPDEM_BUILD_PYTHON)
  creepdem_library(creepdem_pic)
  set_target_properties(creepdem_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
# The contact lanes read the spheres' data by index. g++ 12's generic tuning builds such reads
# from scalar loads; these tuning switches let the AVX2 and AVX-512 clones use the gather
# instructions instead (faster on Intel, BM_Coulomb; engineering notes).
# The same values are loaded either way, so results do not change, and the choice is made at
# build time for every machine alike (tuning, not -march).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mtune-ctrl=use_gather_2parts,use_gather_4parts,use_gather" CREEPDEM_HAS_GATHER_TUNING)
if(CREEPDEM_HAS_GATHER_TUNING)
  set_source_files_properties(creepdem/contact/pair_sweep.cpp PROPERTIES
    COMPILE_OPTIONS "-mtune-ctrl=use_gather_2parts,use_gather_4parts,use_gather")
endif()
