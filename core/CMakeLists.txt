# railcar core: assembly spec and TOML loader, assembler, force kernel,
# integrator, run loop and the `railcar` command (docs/assembly-format.md, docs/model.md).
add_library(railcar_core STATIC
  spec/diagnostics.cpp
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
  loader/set_override.cpp
  assembler/model.cpp
  assembler/kernel_layout.cpp
  assembler/assembler.cpp
  assembler/total_weight.cpp
  assembler/metric_sources.cpp
  kernel/force_kernel.cpp
  kernel/kernel_codegen.cpp
  kernel/compiled_kernel.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/law_headers.cpp
  integrator/rk4.cpp
  rail/rail_check.cpp
  analysis/step_stability.cpp
  run/json_text.cpp
  run/run.cpp
  run/run_metrics.cpp
  run/csv_header.cpp
  run/acceleration.cpp
  run/ride_quality.cpp
  run/welch_psd.cpp)
target_include_directories(railcar_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(railcar_core PUBLIC railcar_util railcar_components Eigen3::Eigen tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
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
target_compile_definitions(railcar_core PRIVATE RAILCAR_CXX_COMPILER="${CMAKE_CXX_COMPILER}")

# The listing's track routines, each written once: RAN, GAUSS and the RAILF1
# shape filter, the Section 5.1 harmonic profile, and MAIN and FUNCT's four RAIL
# generators with their lags. Shared by the built-in rails, the reference port
# in tests/reference and the term_random and harmonic plugins, which link it
# (plugins may use core's listing routines; core includes no plugin). It uses
# the C++ library only. PIC with hidden visibility: linked into plugin
# libraries, which must export only their two aliases.
add_library(railcar_listing_track STATIC
  rail/listing/term_track.cpp rail/listing/term_random.cpp rail/listing/section_5_1.cpp)
target_include_directories(railcar_listing_track PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/rail/listing ${PROJECT_SOURCE_DIR})
set_target_properties(railcar_listing_track PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The run's rail input from the rail registry, overlays and ramp-in (see
# rail/reference_tracks.hpp; the built-in rails are in railcar_plugin_host).
add_library(railcar_reference_rail STATIC rail/reference_tracks.cpp rail/ramp_in_rail.cpp)
target_link_libraries(railcar_reference_rail PUBLIC railcar_core)

# Static equilibrium, linearisation and modes, and their commands (docs/model.md).
add_library(railcar_analysis STATIC
  analysis/force_evaluation.cpp
  analysis/static_equilibrium.cpp
  analysis/modes.cpp
  analysis/rest_start.cpp
  analysis/frequency_response.cpp
  studies/stepped_sweep.cpp
  analysis/rest_gaps.cpp
  analysis/stability.cpp
  app/static_reference.cpp
  app/analysis_model.cpp
  app/modes_command.cpp
  app/frequency_response_command.cpp
  app/bad_input_report.cpp)  # how a refusal is printed: these commands and railcar_main
target_link_libraries(railcar_analysis PUBLIC railcar_core)

# Periodic responses on periodic track and their continuation in speed
# (studies/periodic/, docs/periodic.md): shooting, Floquet multipliers,
# pseudo-arclength continuation, generic over a period map; the car's period map.
add_library(railcar_periodic STATIC
  studies/periodic/shooting.cpp
  studies/periodic/floquet.cpp
  studies/periodic/continuation.cpp
  studies/periodic/car_period_map.cpp
  studies/periodic/speed_response.cpp)
target_link_libraries(railcar_periodic PUBLIC railcar_core railcar_reference_rail railcar_analysis)

# The command line (docs/cli.md): CLI11 (Debian libcli11-dev, header-only, with a CMake config).
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)  # sweep workers
# The command line's file and process handling, also linked by the fuzz targets
# (tests/fuzz: out_folder, plot_inputs, rerun_record): the staged output
# folder, child processes without a shell, plot's CSV reading and gnuplot
# input, the sweep's statistics over seeds, and what rerun takes from a record.
add_library(railcar_app_io STATIC
  app/staged_output.cpp
  app/child_process.cpp
  app/plot_data.cpp
  app/figure_words.cpp
  app/history_channels.cpp
  app/seed_statistics.cpp
  app/progress.cpp
  app/rerun_record.cpp)
target_link_libraries(railcar_app_io PUBLIC railcar_core)
# A case and a sweep as a library (app/case_run.hpp, app/sweep_runner.hpp):
# what the commands, MPI ranks and the Python module run.
add_library(railcar_app STATIC
  app/case_options.cpp
  app/case_run.cpp
  app/case_result.cpp
  app/periodic_track.cpp
  app/run_record.cpp
  app/recorded_defaults.cpp
  app/stop_signals.cpp
  app/failure_report.cpp
  app/sweep_grid.cpp
  app/usage_errors.cpp
  app/sweep_row.cpp
  app/case_files.cpp
  app/sweep_runner.cpp
  app/sweep_outputs.cpp
  app/sweep_inputs.cpp
  app/mpi_launch.cpp
  app/stability_command.cpp)
target_link_libraries(railcar_app PUBLIC railcar_app_io railcar_core railcar_reference_rail railcar_analysis CLI11::CLI11
                                         Threads::Threads)
# MPI sweeps (app/mpi_sweep.hpp, docs/scaling.md): Debian's Open MPI. ON when
# found; the sanitizer preset turns it off (CMakePresets.json).
find_package(MPI COMPONENTS CXX QUIET)
option(RAILCAR_MPI "mpirun -n N railcar sweep over MPI ranks (needs MPI)" ${MPI_CXX_FOUND})
if(RAILCAR_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "RAILCAR_MPI is ON but no MPI was found (Debian: libopenmpi-dev openmpi-bin)")
  endif()
  # Only this file includes mpi.h.
  target_sources(railcar_app PRIVATE app/mpi_sweep.cpp)
  target_link_libraries(railcar_app PRIVATE MPI::MPI_CXX)
else()
  target_sources(railcar_app PRIVATE app/mpi_sweep_none.cpp)
endif()
add_executable(railcar
  app/railcar_main.cpp
  app/run_command.cpp
  app/sweep_command.cpp
  app/rerun_command.cpp
  app/describe_command.cpp
  app/plot_command.cpp
  app/figure_drawing.cpp
  app/psd_command.cpp
  app/analysis_commands.cpp
  app/contact_command.cpp
  app/stepped_sweep_command.cpp
  app/periodic_command.cpp)
target_link_libraries(railcar PRIVATE railcar_app railcar_contact railcar_periodic)
# summary.json's "reproduce" record (app/run_record.cpp): the version and the git
# revision at configure time (a commit after configuring is not seen until the
# next configure; "unknown" outside a git checkout). On that one file only, so
# that a new revision recompiles nothing else.
find_package(Git QUIET)
set(RAILCAR_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE _railcar_rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _railcar_rev_rc)
  if(_railcar_rev_rc EQUAL 0)
    set(RAILCAR_GIT_REVISION "${_railcar_rev}")
  endif()
endif()
set_source_files_properties(app/run_record.cpp PROPERTIES COMPILE_DEFINITIONS
                            "RAILCAR_GIT_REVISION=\"${RAILCAR_GIT_REVISION}\";RAILCAR_VERSION=\"${PROJECT_VERSION}\"")
set_target_properties(railcar PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
