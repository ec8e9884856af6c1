# Tests that drive LAMMPS (library interface) with the plugin loaded.
add_executable(test_pair_lammps main.cpp test_pair_lammps.cpp)
target_link_libraries(test_pair_lammps PRIVATE lammps_interface GTest::gtest)
target_compile_definitions(test_pair_lammps PRIVATE
  PLANEDEM_PLUGIN_PATH="${CMAKE_BINARY_DIR}/planedemplugin.so"
  PLANEDEM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  PLANEDEM_POTENTIALS_DIR="${PROJECT_SOURCE_DIR}/potentials")
add_dependencies(test_pair_lammps planedemplugin)
set(root_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
gtest_discover_tests(test_pair_lammps
  PROPERTIES LABELS "lammps" TIMEOUT 300 ENVIRONMENT "${root_env}"
  DISCOVERY_TIMEOUT 60)

# The same bonded cluster on 1, 2 and 4 MPI ranks (oversubscribed); then the comparison.
find_program(PYTHON3 python3 REQUIRED)
set(cluster_out ${CMAKE_CURRENT_BINARY_DIR}/mpi_cluster)
foreach(run np1 np2 np4 np2off)
  string(REGEX MATCH "[0-9]+" np ${run})
  set(newton on)
  if(run MATCHES "off$")
    set(newton off)
  endif()
  add_test(NAME mpi_cluster_${run}
    COMMAND ${CMAKE_COMMAND} -E env ${root_env}
      timeout 240 ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np}
      ${PROJECT_SOURCE_DIR}/tools/lmp -in ${CMAKE_CURRENT_SOURCE_DIR}/cluster.lmp
      -log ${cluster_out}/${run}.log -screen none -var out ${cluster_out} -var tag ${run}
      -var newton ${newton})
  set_tests_properties(mpi_cluster_${run} PROPERTIES LABELS "mpi" TIMEOUT 300
    FIXTURES_SETUP mpi_cluster FIXTURES_REQUIRED mpi_cluster_dir)
endforeach()
# The same run written to a data file half-way on 4 ranks (np4data), and continued from that
# data file (its contacts file) on 1 rank and on 2 ranks with newton off.
add_test(NAME mpi_cluster_np4data
  COMMAND ${CMAKE_COMMAND} -E env ${root_env}
    timeout 240 ${MPIEXEC_EXECUTABLE} --oversubscribe -np 4
    ${PROJECT_SOURCE_DIR}/tools/lmp -in ${CMAKE_CURRENT_SOURCE_DIR}/cluster.lmp
    -log ${cluster_out}/np4data.log -screen none -var out ${cluster_out} -var tag np4data
    -var half 500)
set_tests_properties(mpi_cluster_np4data PROPERTIES LABELS "mpi" TIMEOUT 300
  FIXTURES_SETUP "mpi_cluster;mpi_cluster_data" FIXTURES_REQUIRED mpi_cluster_dir)
foreach(run np1data np2offdata)
  string(REGEX MATCH "[0-9]+" np ${run})
  set(newton on)
  if(run MATCHES "off")
    set(newton off)
  endif()
  add_test(NAME mpi_cluster_${run}
    COMMAND ${CMAKE_COMMAND} -E env ${root_env}
      timeout 240 ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np}
      ${PROJECT_SOURCE_DIR}/tools/lmp -in ${CMAKE_CURRENT_SOURCE_DIR}/cluster_from_data.lmp
      -log ${cluster_out}/${run}.log -screen none -var out ${cluster_out} -var tag ${run}
      -var newton ${newton} -var data ${cluster_out}/np4data.data)
  set_tests_properties(mpi_cluster_${run} PROPERTIES LABELS "mpi" TIMEOUT 300
    FIXTURES_SETUP mpi_cluster FIXTURES_REQUIRED "mpi_cluster_dir;mpi_cluster_data")
endforeach()
add_test(NAME mpi_cluster_dir COMMAND ${CMAKE_COMMAND} -E make_directory ${cluster_out})
set_tests_properties(mpi_cluster_dir PROPERTIES FIXTURES_SETUP mpi_cluster_dir)
add_test(NAME mpi_cluster_compare
  COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_cluster.py ${cluster_out} np1 np2 np4 np2off
    np4data np1data np2offdata)
set_tests_properties(mpi_cluster_compare PROPERTIES LABELS "mpi" FIXTURES_REQUIRED mpi_cluster)

# The bonded patch torn in two at 200 m/s (tear.lmp) on 1, 2 and 4 ranks, newton on and off:
# every bond across the cut counts as broken, none as lost.
set(tear_out ${CMAKE_CURRENT_BINARY_DIR}/mpi_tear)
foreach(run np1 np2 np4 np4off)
  string(REGEX MATCH "[0-9]+" np ${run})
  set(newton on)
  if(run MATCHES "off$")
    set(newton off)
  endif()
  add_test(NAME mpi_tear_${run}
    COMMAND ${CMAKE_COMMAND} -E env ${root_env}
      timeout 240 ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np}
      ${PROJECT_SOURCE_DIR}/tools/lmp -in ${CMAKE_CURRENT_SOURCE_DIR}/tear.lmp
      -log ${tear_out}/${run}.log -screen none -var out ${tear_out} -var tag ${run}
      -var newton ${newton})
  set_tests_properties(mpi_tear_${run} PROPERTIES LABELS "mpi" TIMEOUT 300
    FIXTURES_SETUP mpi_tear FIXTURES_REQUIRED mpi_tear_dir)
endforeach()
add_test(NAME mpi_tear_dir COMMAND ${CMAKE_COMMAND} -E make_directory ${tear_out})
set_tests_properties(mpi_tear_dir PROPERTIES FIXTURES_SETUP mpi_tear_dir)
add_test(NAME mpi_tear_compare
  COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_tear.py ${tear_out} np1 np2 np4 np4off)
set_tests_properties(mpi_tear_compare PROPERTIES LABELS "mpi" FIXTURES_REQUIRED mpi_tear)
