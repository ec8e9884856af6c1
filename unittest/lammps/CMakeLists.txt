# Tests that drive LAMMPS (library interface) with the plugin loaded: one executable, a source
# file per concern, their shared decks in decks.h.
add_executable(test_pair_lammps main.cpp
  test_closed_forms.cpp      # one contact against its closed forms
  test_restart_data.cpp      # runs continued: split, from restart and from data files
  test_input.cpp             # bad input, material files, feature keywords, special_bonds
  test_bookkeeping.cpp       # bonds and histories that leave the list or are moved; newton
  test_output.cpp            # computes, write_data, damage, statistics, the log, the run report
  test_conservation.cpp      # momentum and the energy ledgers
  test_stability.cpp)        # timestep stability and its guards
target_link_libraries(test_pair_lammps PRIVATE lammps_interface GTest::gtest)
# the pair style's header, for the key its histories carry (a restart file's bytes are located by it)
target_include_directories(test_pair_lammps PRIVATE ${PROJECT_SOURCE_DIR}/src/lammps
  ${PROJECT_SOURCE_DIR}/src/core)
target_compile_definitions(test_pair_lammps PRIVATE
  PLANEDEM_PLUGIN_PATH="${CMAKE_BINARY_DIR}/planedemplugin.so"
  PLANEDEM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  PLANEDEM_POTENTIALS_DIR="${PROJECT_SOURCE_DIR}/potentials")
add_dependencies(test_pair_lammps planedemplugin)
set(root_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
gtest_discover_tests(test_pair_lammps
  PROPERTIES LABELS "lammps" TIMEOUT 300 ENVIRONMENT "${root_env}"
  DISCOVERY_TIMEOUT 60)

# mpi_<prefix>_<run> for each run (np<N>[off][data]): a deck on N MPI ranks (oversubscribed),
# newton off where the name says so, its log and outputs in <out>/<run>.*; extra arguments
# follow the deck's own.
function(add_mpi_runs prefix deck out fixture)
  cmake_parse_arguments(ARG "" "REQUIRES" "RUNS;ARGS" ${ARGN})
  foreach(run ${ARG_RUNS})
    string(REGEX MATCH "[0-9]+" np ${run})
    set(newton on)
    if(run MATCHES "off")
      set(newton off)
    endif()
    add_test(NAME mpi_${prefix}_${run}
      COMMAND ${CMAKE_COMMAND} -E env ${root_env}
        timeout 240 ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np}
        ${PROJECT_SOURCE_DIR}/tools/lmp -in ${CMAKE_CURRENT_SOURCE_DIR}/${deck}
        -log ${out}/${run}.log -screen none -var out ${out} -var tag ${run}
        -var newton ${newton} ${ARG_ARGS})
    set_tests_properties(mpi_${prefix}_${run} PROPERTIES LABELS "mpi" TIMEOUT 300
      FIXTURES_SETUP ${fixture} FIXTURES_REQUIRED "${fixture}_dir;${ARG_REQUIRES}")
  endforeach()
  add_test(NAME mpi_${prefix}_dir_${fixture} COMMAND ${CMAKE_COMMAND} -E make_directory ${out})
  set_tests_properties(mpi_${prefix}_dir_${fixture} PROPERTIES FIXTURES_SETUP ${fixture}_dir)
endfunction()

# The same bonded cluster on 1, 2 and 4 MPI ranks, newton off on 2; the same run written to a
# data file half-way on 4 ranks (np4data), and continued from that data file (its contacts
# file) on 1 rank and on 2 ranks with newton off; on 3 ranks with comm_style tiled (newton
# off, which it needs); then the comparison.
find_program(PYTHON3 python3 REQUIRED)
set(cluster_out ${CMAKE_CURRENT_BINARY_DIR}/mpi_cluster)
add_mpi_runs(cluster cluster.lmp ${cluster_out} mpi_cluster RUNS np1 np2 np4 np2off)
add_mpi_runs(cluster cluster.lmp ${cluster_out} mpi_cluster_data RUNS np4data ARGS -var half 500)
add_mpi_runs(cluster cluster_from_data.lmp ${cluster_out} mpi_cluster_continued
  RUNS np1data np2offdata ARGS -var data ${cluster_out}/np4data.data REQUIRES mpi_cluster_data)
add_mpi_runs(cluster cluster.lmp ${cluster_out} mpi_cluster_tiled RUNS np3offtiled
  ARGS -var comm tiled)
add_test(NAME mpi_cluster_compare
  COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_cluster.py ${cluster_out} np1 np2 np4 np2off
    np4data np1data np2offdata np3offtiled)
set_tests_properties(mpi_cluster_compare PROPERTIES LABELS "mpi"
  FIXTURES_REQUIRED "mpi_cluster;mpi_cluster_data;mpi_cluster_continued;mpi_cluster_tiled")

# write_restart between two runs (lattice.lmp: atoms on the box's and the subdomains' edges) on
# 1 to 4 ranks, and the restart files read back on other rank counts: every run follows the
# uninterrupted one on 1 rank (write_restart used to hand pairs each other's histories).
set(lattice_out ${CMAKE_CURRENT_BINARY_DIR}/mpi_lattice)
add_mpi_runs(lattice lattice.lmp ${lattice_out} mpi_lattice RUNS np1)
add_mpi_runs(lattice lattice.lmp ${lattice_out} mpi_lattice_restart RUNS np1half np2half np3half
  np4half np2offhalf ARGS -var half 150)
foreach(read np1read4 np2read4 np3read1 np4read2)
  string(REGEX MATCH "[0-9]+$" writer ${read})
  add_mpi_runs(lattice lattice_from_restart.lmp ${lattice_out} mpi_lattice_${read} RUNS ${read}
    ARGS -var restart ${lattice_out}/np${writer}half.restart REQUIRES mpi_lattice_restart)
endforeach()
add_mpi_runs(lattice lattice.lmp ${lattice_out} mpi_lattice_preno RUNS np2preno
  ARGS -var half 100 -var mode preno)
add_mpi_runs(lattice lattice_from_restart.lmp ${lattice_out} mpi_lattice_np1readpreno
  RUNS np1readpreno ARGS -var restart ${lattice_out}/np2preno.150.restart
  REQUIRES mpi_lattice_preno)
add_test(NAME mpi_lattice_compare
  COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_cluster.py ${lattice_out} np1 np1half
    np2half np3half np4half np2offhalf np1read4 np2read4 np3read1 np4read2 np2preno np1readpreno)
set_tests_properties(mpi_lattice_compare PROPERTIES LABELS "mpi"
  FIXTURES_REQUIRED "mpi_lattice;mpi_lattice_restart;mpi_lattice_np1read4;mpi_lattice_np2read4;mpi_lattice_np3read1;mpi_lattice_np4read2;mpi_lattice_preno;mpi_lattice_np1readpreno")

# The bonded patch torn in two at 200 m/s (tear.lmp) on 1, 2 and 4 ranks, newton on and off:
# every bond across the cut counts as broken, none as lost.
set(tear_out ${CMAKE_CURRENT_BINARY_DIR}/mpi_tear)
add_mpi_runs(tear tear.lmp ${tear_out} mpi_tear RUNS np1 np2 np4 np4off)
add_test(NAME mpi_tear_compare
  COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_tear.py ${tear_out} np1 np2 np4 np4off)
set_tests_properties(mpi_tear_compare PROPERTIES LABELS "mpi" FIXTURES_REQUIRED mpi_tear)
