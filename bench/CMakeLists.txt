# Google Benchmark programs (see docs/performance.md).
add_executable(railcar_derivative_bench derivative_bench.cpp)
target_link_libraries(railcar_derivative_bench PRIVATE railcar_loader railcar_run term_reference_lib benchmark::benchmark)
target_compile_definitions(railcar_derivative_bench PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")

add_executable(railcar_run_bench run_bench.cpp)
target_link_libraries(railcar_run_bench PRIVATE railcar_loader railcar_run term_reference_lib benchmark::benchmark)
target_compile_definitions(railcar_run_bench PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")
# The track plugins are loaded from the build tree at run time.
add_dependencies(railcar_run_bench railcar_plugin_term_random railcar_plugin_fra_psd)

add_executable(railcar_run_metrics_bench run_metrics_bench.cpp)
target_link_libraries(railcar_run_metrics_bench PRIVATE railcar_loader railcar_run benchmark::benchmark)
target_compile_definitions(railcar_run_metrics_bench PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")

# `railcar sweep` on 1 and 2 jobs, the real executable (sweep_bench.cpp),
# started without a shell (core/util/child_process.hpp: run_child).
add_executable(railcar_sweep_bench sweep_bench.cpp)
target_link_libraries(railcar_sweep_bench PRIVATE railcar_util benchmark::benchmark)
target_compile_definitions(railcar_sweep_bench PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies"
                                                       RAILCAR_EXE="$<TARGET_FILE:railcar>")
add_dependencies(railcar_sweep_bench railcar)

# A single `railcar run`'s whole cost, the real executable (single_run_bench.cpp, docs/performance.md).
add_executable(railcar_single_run_bench single_run_bench.cpp)
target_link_libraries(railcar_single_run_bench PRIVATE railcar_loader railcar_run railcar_util benchmark::benchmark)
target_compile_definitions(railcar_single_run_bench PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies"
                                                            RAILCAR_EXE="$<TARGET_FILE:railcar>")
add_dependencies(railcar_single_run_bench railcar railcar_plugin_fra_psd)
# Run (a) against the gfortran transcription of the listing, -O2 (the tests') and -O3 -march=native.
if(TARGET term_fortran)
  target_compile_definitions(railcar_single_run_bench PRIVATE TERM_FORTRAN_O2="$<TARGET_FILE:term_fortran>"
                                                              TERM_FORTRAN_NATIVE="$<TARGET_FILE:term_fortran_native>")
  add_dependencies(railcar_single_run_bench term_fortran term_fortran_native)
endif()

# The parts of a sweep that do not scale with ranks, in process (sweep_serial_bench.cpp, docs/scaling.md).
add_executable(railcar_sweep_serial_bench sweep_serial_bench.cpp)
target_link_libraries(railcar_sweep_serial_bench PRIVATE railcar_studies benchmark::benchmark)
target_compile_definitions(railcar_sweep_serial_bench PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")
add_dependencies(railcar_sweep_serial_bench railcar_plugin_fra_psd)

# `mpirun -n 1|2 railcar sweep`, the real executables (mpi_sweep_bench.cpp, docs/scaling.md).
if(RAILCAR_MPI)
  add_executable(railcar_mpi_sweep_bench mpi_sweep_bench.cpp)
  target_link_libraries(railcar_mpi_sweep_bench PRIVATE railcar_util benchmark::benchmark)  # run_child
  target_compile_definitions(railcar_mpi_sweep_bench PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies"
                             RAILCAR_EXE="$<TARGET_FILE:railcar>" RAILCAR_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(railcar_mpi_sweep_bench railcar)
endif()

# The derivative bench runs to the end and reports its paired ratios (a smoke
# test of the program, not a timing: every benchmark for about a millisecond).
add_test(NAME bench_derivative_runs
         COMMAND railcar_derivative_bench --benchmark_min_time=0.001)
set_tests_properties(bench_derivative_runs PROPERTIES PASS_REGULAR_EXPRESSION "ratio_median=.*ratio_median="
                     FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

# The 3-D hopper's 20 s run and 40-speed scan beside the vertical car's (hopper_3d_bench.cpp, docs/performance.md).
add_executable(railcar_hopper_3d_bench hopper_3d_bench.cpp)
target_link_libraries(railcar_hopper_3d_bench PRIVATE railcar_analysis railcar_loader railcar_run benchmark::benchmark)
target_compile_definitions(railcar_hopper_3d_bench PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")

# `railcar stability`'s 40-speed scan in process (stability_bench.cpp, docs/performance.md).
add_executable(railcar_stability_bench stability_bench.cpp)
target_link_libraries(railcar_stability_bench PRIVATE railcar_analysis railcar_loader benchmark::benchmark)
target_compile_definitions(railcar_stability_bench PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")

# The periodic responses' stability on a car against the difference step and
# finite perturbations (periodic_stability_probe.cpp, docs/periodic.md).
add_executable(railcar_periodic_stability_probe periodic_stability_probe.cpp)
target_link_libraries(railcar_periodic_stability_probe PRIVATE railcar_studies)

# The rigid contact's two-contact curve at flange contact, traced by roll with a
# brute-force search, beside the table (flange_fold_probe.cpp, issue #25/#28).
add_executable(railcar_flange_fold_probe flange_fold_probe.cpp)
target_link_libraries(railcar_flange_fold_probe PRIVATE railcar_contact)
# Quasi-static flange climb with the elastic per-wheel contact against Nadal's
# limit (elastic_flange_probe.cpp, issue #25/#28, docs/lateral.md).
add_executable(railcar_elastic_flange_probe elastic_flange_probe.cpp)
target_link_libraries(railcar_elastic_flange_probe PRIVATE railcar_contact)
# A roll-free wheelset's lateral force on the elastic normal contact against the
# rigid law's push and virtual work (elastic_stiffness_probe.cpp, docs/lateral.md).
add_executable(railcar_elastic_stiffness_probe elastic_stiffness_probe.cpp)
target_link_libraries(railcar_elastic_stiffness_probe PRIVATE railcar_contact)

# The car's period map in lanes against one at a time (periodic_lanes_bench.cpp, docs/periodic.md "Lanes").
add_executable(railcar_periodic_lanes_bench periodic_lanes_bench.cpp)
target_link_libraries(railcar_periodic_lanes_bench PRIVATE railcar_studies benchmark::benchmark)
target_compile_definitions(railcar_periodic_lanes_bench PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")

# The wheel-climb flag at every step against an RK4 step of the 3-D hopper (wheel_climb_bench.cpp, docs/metrics.md).
add_executable(railcar_wheel_climb_bench wheel_climb_bench.cpp)
target_link_libraries(railcar_wheel_climb_bench PRIVATE railcar_loader railcar_run benchmark::benchmark)
target_compile_definitions(railcar_wheel_climb_bench PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies")
# Where the elastic wheel law's contact branches enter and leave the table, and
# how deep, with the track in series and without (elastic_track_branch_probe.cpp, docs/lateral.md).
add_executable(railcar_elastic_track_branch_probe elastic_track_branch_probe.cpp)
target_link_libraries(railcar_elastic_track_branch_probe PRIVATE railcar_analysis railcar_loader)
