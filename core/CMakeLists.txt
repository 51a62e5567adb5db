# railcar core: one static library per folder, each linking only the layers
# below it (docs/architecture.md draws them; tests/framework/layering_check.cmake
# enforces their includes). core/util, core/contact and core/plugins have their
# own CMakeLists.txt; the command line is cli/.

# ---- core/output: how bytes reach files and stderr: the staged output folder,
# case files, byte coding, JSON and CSV headers, progress and failure reports.
add_library(railcar_output STATIC
  output/staged_output.cpp
  output/case_files.cpp
  output/json_text.cpp
  output/csv_header.cpp
  output/bad_input_report.cpp  # how a refusal is printed
  output/failure_report.cpp
  output/progress.cpp)
target_include_directories(railcar_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcar_output PUBLIC railcar_util nlohmann_json::nlohmann_json)

# ---- core/spec: the assembly as read, before it is a model.
add_library(railcar_spec STATIC spec/diagnostics.cpp)
target_include_directories(railcar_spec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcar_spec PUBLIC railcar_components railcar_util Eigen3::Eigen)

# ---- core/loader: TOML files to an AssemblySpec (docs/assembly-format.md).
add_library(railcar_loader STATIC
  loader/toml_loader.cpp
  loader/file_reader.cpp
  loader/component_reader.cpp
  loader/repeat_blocks.cpp
  loader/extends.cpp
  loader/solver_reader.cpp
  loader/rail_reader.cpp
  loader/plugins_reader.cpp
  loader/track_options.cpp
  loader/type_settings.cpp
  loader/truck_reader.cpp
  loader/car_reader.cpp
  loader/decimal_sum.cpp
  loader/connectivity.cpp
  loader/set_override.cpp)
target_link_libraries(railcar_loader PUBLIC railcar_spec railcar_plugin_host railcar_util tomlplusplus::tomlplusplus)

# ---- core/assembler: the Model (flat per-type arrays, the kernel's one
# description, core/assembler/kernel_program.hpp) built from the spec.
add_library(railcar_assembler STATIC
  assembler/model.cpp
  assembler/kernel_layout.cpp
  assembler/assembler.cpp
  assembler/total_weight.cpp
  assembler/metric_sources.cpp
  assembler/wheel_forces.cpp)
target_link_libraries(railcar_assembler PUBLIC railcar_spec railcar_plugin_host railcar_components railcar_util
                                               Eigen3::Eigen nlohmann_json::nlohmann_json)

# ---- core/kernel: the force kernel, generic (interpreting the Model's kernel
# description) and compiled (the generator writing it out), over the assembler.
add_library(railcar_kernel STATIC
  kernel/force_kernel.cpp
  kernel/kernel_codegen.cpp
  kernel/compiled_kernel.cpp
  kernel/lane_batch.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/law_headers.cpp)
target_link_libraries(railcar_kernel PUBLIC railcar_assembler)
# The connector law headers, embedded for the compiled kernel (core/kernel/law_headers.hpp).
file(GLOB RAILCAR_LAW_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/components/connectors/*.hpp)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/law_headers.cpp
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/law_headers.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_law_headers.cmake
  DEPENDS ${RAILCAR_LAW_HEADERS} ${PROJECT_SOURCE_DIR}/cmake/embed_law_headers.cmake
  COMMENT "Embedding the connector law headers for the compiled kernel")
# The compiled kernel (kernel/compiled_kernel.cpp) compiles its generated source
# with the compiler railcar is built with, unless RAILCAR_CXX says otherwise.
target_compile_definitions(railcar_kernel PRIVATE RAILCAR_CXX_COMPILER="${CMAKE_CXX_COMPILER}")

# ---- core/rail/listing: the listing's track routines, each written once: RAN,
# GAUSS and the RAILF1 shape filter, the Section 5.1 harmonic profile, and MAIN
# and FUNCT's four RAIL generators with their lags. Shared by the built-in
# rails, the reference port in tests/reference and the term_random and harmonic
# plugins, which link it (plugins may use core's listing routines; core
# includes no plugin). It uses the C++ library only. PIC with hidden
# visibility: linked into plugin libraries, which must export only their two aliases.
add_library(railcar_listing_track STATIC
  rail/listing/term_track.cpp rail/listing/term_random.cpp rail/listing/section_5_1.cpp)
target_include_directories(railcar_listing_track PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/rail/listing ${PROJECT_SOURCE_DIR})
set_target_properties(railcar_listing_track PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# ---- core/rail: the track as a function of distance (profiles, overlays,
# periodic profiles), the generator check, and the run's rail input from the
# rail registry, overlays and ramp-in (rail/reference_tracks.hpp; the built-in
# rails themselves register with the registry, core/plugins/builtin_rails.cpp).
add_library(railcar_rail STATIC
  rail/rail_check.cpp
  rail/profile_rail.cpp
  rail/overlaid_rail.cpp
  rail/periodic_profile.cpp
  rail/reference_tracks.cpp
  rail/ramp_in_rail.cpp
  rail/track_geometry.cpp
  rail/track_geometry_file.cpp)
target_link_libraries(railcar_rail PUBLIC railcar_kernel railcar_plugin_host railcar_spec railcar_listing_track)
# The track's curves as data (rail/track_geometry_file.hpp reads its TOML form).
target_link_libraries(railcar_rail PRIVATE tomlplusplus::tomlplusplus)

# ---- core/integrator: the RK4 step over the kernel.
add_library(railcar_integrator STATIC integrator/rk4.cpp integrator/lane_rk4.cpp)
target_link_libraries(railcar_integrator PUBLIC railcar_kernel railcar_rail)

# ---- core/analysis: static equilibrium, linearisation, modes, frequency
# response, linear stability, the step-size stability bound (docs/model.md).
add_library(railcar_analysis STATIC
  analysis/force_evaluation.cpp
  analysis/equilibrium_key.cpp
  analysis/static_equilibrium.cpp
  analysis/modes.cpp
  analysis/linearisation_report.cpp
  analysis/rest_start.cpp
  analysis/frequency_response.cpp
  analysis/rest_gaps.cpp
  analysis/stability.cpp
  analysis/step_stability.cpp
  analysis/curving.cpp)
target_link_libraries(railcar_analysis PUBLIC railcar_kernel railcar_rail railcar_integrator)

# ---- core/run: the run loop, its metrics, accelerations, ride and PSDs.
add_library(railcar_run STATIC
  run/run.cpp
  run/curved_track.cpp
  run/lane_run.cpp
  run/run_metrics.cpp
  run/acceleration.cpp
  run/ride_quality.cpp
  run/lateral_hunting.cpp
  run/derailment_quotients.cpp
  run/derailment_cause.cpp
  run/curving_report.cpp
  run/nonlinear_critical_speed.cpp
  run/welch_psd.cpp)
target_link_libraries(railcar_run PUBLIC railcar_analysis railcar_integrator railcar_rail railcar_kernel railcar_output)

# ---- core/plotting: plot's CSV reading, its figures' words and gnuplot
# input, and the history channels a run records.
add_library(railcar_plotting STATIC
  plotting/plot_data.cpp
  plotting/figure_words.cpp
  plotting/figure_drawing.cpp
  plotting/history_channels.cpp)
target_link_libraries(railcar_plotting PUBLIC railcar_run railcar_assembler railcar_output railcar_util)

# ---- core/case: one case (a run of a car file with its options) as a
# library, what the commands, sweep workers, MPI ranks and the Python module
# run, and the record that redoes it (summary.json "reproduce", rerun).
# CLI11: the case options are command-line options, shared by every command
# that runs a case.
add_library(railcar_case STATIC
  case/case_options.cpp
  case/case_run.cpp
  case/case_result.cpp
  case/analysis_model.cpp
  case/static_reference.cpp
  case/run_record.cpp
  case/rerun_record.cpp
  case/recorded_defaults.cpp)
target_link_libraries(railcar_case PUBLIC railcar_plotting railcar_run railcar_analysis railcar_loader railcar_output
                                          CLI11::CLI11)
# summary.json's "reproduce" record (case/run_record.cpp): the version (at
# configure time) and the git revision of HEAD at build time: a custom target
# that runs at every build rewrites a one-function source
# (cmake/git_revision.cmake) only where the revision changed, so a build after
# a commit recompiles that file and relinks, and any other build touches
# nothing ("unknown" outside a git checkout or without git).
find_package(Git QUIET)
set(RAILCAR_GIT_REVISION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.cpp)
set(_railcar_git_revision_command ${CMAKE_COMMAND} "-DGIT=${GIT_EXECUTABLE}" "-DSOURCE=${PROJECT_SOURCE_DIR}"
    "-DOUT=${RAILCAR_GIT_REVISION_SOURCE}" -P ${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake)
execute_process(COMMAND ${_railcar_git_revision_command})  # so that the source exists from the configure on
add_custom_target(railcar_git_revision COMMAND ${_railcar_git_revision_command}
                  BYPRODUCTS ${RAILCAR_GIT_REVISION_SOURCE} COMMENT "" VERBATIM)
target_sources(railcar_case PRIVATE ${RAILCAR_GIT_REVISION_SOURCE})
add_dependencies(railcar_case railcar_git_revision)
set_source_files_properties(case/run_record.cpp PROPERTIES COMPILE_DEFINITIONS "RAILCAR_VERSION=\"${PROJECT_VERSION}\"")

# ---- core/studies: many cases: the sweep (grid, plan, runner, rows, outputs,
# statistics over seeds, MPI transport), the stepped speed sweep, and the
# periodic responses on periodic track with their continuation in speed
# (studies/periodic/, docs/periodic.md).
add_library(railcar_studies STATIC
  studies/sweep_grid.cpp
  studies/sweep_row.cpp
  studies/sweep_runner.cpp
  studies/sweep_inputs.cpp
  studies/sweep_outputs.cpp
  studies/seed_statistics.cpp
  studies/mpi_launch.cpp
  studies/periodic_track.cpp
  studies/stepped_sweep.cpp
  studies/chapter11_regimen.cpp
  studies/chapter11_report.cpp
  studies/chapter11_study.cpp
  studies/periodic/shooting.cpp
  studies/periodic/newton_picard.cpp
  studies/periodic/floquet.cpp
  studies/periodic/perturbation_growth.cpp
  studies/periodic/poincare_section.cpp
  studies/periodic/continuation.cpp
  studies/periodic/car_period_map.cpp
  studies/periodic/speed_response.cpp
  studies/periodic/sweep_check.cpp)
target_link_libraries(railcar_studies PUBLIC railcar_case railcar_run railcar_rail railcar_analysis railcar_output
                                             Threads::Threads)
# The chapter11 regimen file read from the source tree (assemblies/chapter11/regimen.toml), as the profiles are.
target_link_libraries(railcar_studies PRIVATE tomlplusplus::tomlplusplus)
set_source_files_properties(studies/chapter11_regimen.cpp PROPERTIES
                            COMPILE_DEFINITIONS "RAILCAR_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
# MPI sweeps (studies/mpi_sweep.hpp, docs/scaling.md): Debian's Open MPI. ON when
# found; the sanitizer preset turns it off (CMakePresets.json).
find_package(MPI COMPONENTS CXX QUIET)
option(RAILCAR_MPI "mpirun -n N railcar sweep over MPI ranks (needs MPI)" ${MPI_CXX_FOUND})
if(RAILCAR_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "RAILCAR_MPI is ON but no MPI was found (Debian: libopenmpi-dev openmpi-bin)")
  endif()
  # Only this file includes mpi.h.
  target_sources(railcar_studies PRIVATE studies/mpi_sweep.cpp)
  target_link_libraries(railcar_studies PRIVATE MPI::MPI_CXX)
else()
  target_sources(railcar_studies PRIVATE studies/mpi_sweep_none.cpp)
endif()
