# `mpirun -n 2 railcar sweep` over localhost against one process
# (mpi_sweep_test.cmake). Only with RAILCAR_MPI (off in the sanitizer preset).
# same_cases, failed_cases: the same with --case-outputs (each case's files, gathered to rank 0).
foreach(test same failed bad same_cases failed_cases)
  string(REGEX REPLACE "_cases$" "" case ${test})
  set(case_outputs OFF)
  if(test MATCHES "_cases$")
    set(case_outputs ON)
  endif()
  add_test(NAME mpi_sweep_${test}
           COMMAND ${CMAKE_COMMAND} -DRAILCAR=$<TARGET_FILE:railcar> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -DASSEMBLY=${PROJECT_SOURCE_DIR}/assemblies/listing_car.toml
                   -DFAULTS_PLUGIN=$<TARGET_FILE:test_plugin_cli_faults> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tmp/${test}
                   -DCASE=${case} -DCASE_OUTPUTS=${case_outputs} -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep_test.cmake)
  # The root flags also as environment (an mpirun that lacks --allow-run-as-root
  # still reads them); the kernel cache in the build tree.
  set_tests_properties(mpi_sweep_${test} PROPERTIES LABELS "mpi" TIMEOUT 120
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;RAILCAR_CACHE_DIR=${PROJECT_BINARY_DIR}/kernel-cache")
endforeach()
