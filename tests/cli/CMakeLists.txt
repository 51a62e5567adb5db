# The railcar command end to end (docs/cli.md): the real executable, run as a
# child process, its outputs parsed.
add_executable(railcar_cli_tests run_test.cpp rerun_test.cpp sweep_test.cpp sweep_grid_test.cpp safety_test.cpp signal_test.cpp
               no_shell_test.cpp every_assembly_test.cpp docs_and_analysis_test.cpp ride_test.cpp derailment_test.cpp kernel_cache_test.cpp
               file_io_test.cpp input_refusals_test.cpp contact_test.cpp console_views_test.cpp periodic_test.cpp
               chapter11_test.cpp)
target_link_libraries(railcar_cli_tests PRIVATE railcar_studies GTest::gtest_main Boost::headers)  # run_child: nm
# A plugin failing on purpose mid-run (a throwing or NaN law, an impossible rail).
railcar_add_plugin(test_plugin_cli_faults cli_faults_plugin.cpp)
set_target_properties(test_plugin_cli_faults PROPERTIES OUTPUT_NAME cli_faults
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
# A library planted in a kernel cache (kernel_cache_test.cpp): it must never be loaded.
add_library(test_planted_kernel MODULE planted_kernel.cpp)
set_target_properties(test_planted_kernel PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
add_dependencies(railcar_cli_tests railcar railcar_plugin_harmonic railcar_plugin_defect test_plugin_cli_faults
                 test_planted_kernel)
target_compile_definitions(railcar_cli_tests PRIVATE
  RAILCAR_EXE="$<TARGET_FILE:railcar>"
  RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies"
  RAILCAR_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  RAILCAR_PLUGIN_BUILD_DIR="$<TARGET_FILE_DIR:railcar_plugin_harmonic>"
  RAILCAR_FAULTS_PLUGIN="$<TARGET_FILE:test_plugin_cli_faults>"
  RAILCAR_PLANTED_KERNEL="$<TARGET_FILE:test_planted_kernel>"
  RAILCAR_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
include(GoogleTest)
# The compiled kernel's cache in the build tree, not ~/.cache.
gtest_discover_tests(railcar_cli_tests PROPERTIES ENVIRONMENT "RAILCAR_CACHE_DIR=${PROJECT_BINARY_DIR}/kernel-cache")

# The staged output folder in process (core/output/staged_output.hpp): the
# failures that cannot be arranged from outside (a rename that fails); the
# sweep's statistics over seeds against hand-computed values; rerun's record
# bounds and allowed options (core/case/rerun_record.hpp).
add_executable(railcar_app_io_tests staged_output_test.cpp seed_statistics_test.cpp plot_data_test.cpp progress_test.cpp
               rerun_record_test.cpp chapter11_report_test.cpp)
target_link_libraries(railcar_app_io_tests PRIVATE railcar_studies GTest::gtest_main)
target_compile_definitions(railcar_app_io_tests PRIVATE RAILCAR_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
gtest_discover_tests(railcar_app_io_tests)

# The sweep library in process (core/studies/sweep_runner.hpp): the rows' bytes,
# cases run alone against the threaded sweep, the files from rows in case order.
add_executable(railcar_sweep_runner_tests sweep_runner_test.cpp case_result_test.cpp)
target_link_libraries(railcar_sweep_runner_tests PRIVATE railcar_studies GTest::gtest_main)
target_compile_definitions(railcar_sweep_runner_tests PRIVATE RAILCAR_ASSEMBLIES_DIR="${PROJECT_SOURCE_DIR}/assemblies"
  RAILCAR_PLUGIN_BUILD_DIR="$<TARGET_FILE_DIR:railcar_plugin_fra_psd>")
add_dependencies(railcar_sweep_runner_tests railcar_plugin_fra_psd)  # --seeds needs a generator
gtest_discover_tests(railcar_sweep_runner_tests PROPERTIES ENVIRONMENT "RAILCAR_CACHE_DIR=${PROJECT_BINARY_DIR}/kernel-cache")

# scripts/make_figures.sh --quick: the figure script's every railcar command
# (the seed studies' sweeps and `railcar plot` of each docs figure), on a
# reduced grid into the build tree (issue #14: every figure by a script, in a test).
# About 13 s of CPU (nine sweeps): left out of the sanitizer pass, whose other
# CLI tests run the same commands.
find_program(RAILCAR_GNUPLOT gnuplot)
if(RAILCAR_GNUPLOT AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME make_figures_quick COMMAND ${PROJECT_SOURCE_DIR}/scripts/make_figures.sh --quick)
  set_tests_properties(make_figures_quick PROPERTIES ENVIRONMENT
    "RAILCAR=$<TARGET_FILE:railcar>;FIGURES_WORK=${CMAKE_CURRENT_BINARY_DIR}/tmp/figures-quick;RAILCAR_CACHE_DIR=${PROJECT_BINARY_DIR}/kernel-cache")
endif()

# summary.json's git_revision follows HEAD at build time (cmake/git_revision.cmake,
# core/CMakeLists.txt): in a scratch repository, the generated source holds HEAD,
# is not rewritten while HEAD stays (so an incremental build recompiles nothing
# for it) and holds the new HEAD after a commit; "unknown" outside a checkout.
find_package(Git QUIET)
if(GIT_FOUND)
  add_test(NAME git_revision_follows_head
           COMMAND ${CMAKE_COMMAND} "-DGIT=${GIT_EXECUTABLE}" "-DSCRIPT=${PROJECT_SOURCE_DIR}/cmake/git_revision.cmake"
                   "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/git_revision_test" -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision_test.cmake)
endif()
