find_package(GTest REQUIRED)
include(GoogleTest)

# --- GoogleTest suites without LAMMPS, label unit
function(add_unit_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE planedem_support GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS "unit")
endfunction()

# the contact-law core: one test file per header of src/core, core/test_<header>.cpp
# (contact_result.h, plain structs, is covered by test_plane_contact)
foreach(header contact_params contact_state contact_step damping_width history_layout interval_set
               kinematics material_table normal_profile normal_resultants polynomial
               quadrature reanchor region_rule slip_profile stable_timestep tangential_cap trig
               virtual_work work)
  add_unit_test(test_${header} core/test_${header}.cpp)
endforeach()
add_unit_test(test_plane_contact core/test_plane_contact.cpp)
# the N-element (flat-joint) law of support/quadrature_law.h, which bench/quadrature_bench.cpp
# compares with the kernel
add_unit_test(test_quadrature_law support/test_quadrature_law.cpp)
# the kernel against the point-wise history reference (the same elements) through whole
# trajectories: cycles, reversed loops, material joining, rolling
add_unit_test(test_pointwise_history support/test_pointwise_history.cpp)
# spinning pairs (bench/spin_energy.md): a bond with moment work and an unbonded contact never
# gain energy; the paper's moment swings it
add_executable(test_energy_under_spin ../bench/spin_energy/test_energy_under_spin.cpp)
target_link_libraries(test_energy_under_spin PRIVATE planedem_support GTest::gtest_main)
gtest_discover_tests(test_energy_under_spin PROPERTIES LABELS "unit")

if(PLANEDEM_HAVE_LAMMPS)
  add_subdirectory(lammps)
  add_subdirectory(examples)
endif()

# --- fuzz driver of the core (a short seeded run; see unittest/fuzz/fuzz_contact.cpp)
add_executable(fuzz_contact fuzz/fuzz_contact.cpp)
target_link_libraries(fuzz_contact PRIVATE planedem_support)
add_test(NAME fuzz_contact_short COMMAND fuzz_contact --evaluations 200000 --seed 1)
set_tests_properties(fuzz_contact_short PROPERTIES LABELS "unit" TIMEOUT 300)

# --- seeded random driver of the coefficient parser and the material-file reader
add_executable(fuzz_coefficients fuzz/fuzz_coefficients.cpp)
target_link_libraries(fuzz_coefficients PRIVATE planedem_core)
add_test(NAME fuzz_coefficients_short COMMAND fuzz_coefficients --executions 50000 --seed 1)
set_tests_properties(fuzz_coefficients_short PROPERTIES LABELS "unit" TIMEOUT 300)

# --- no function of src/ longer than 80 lines, signature to closing brace (tools/function_lengths.py)
add_test(NAME function_lengths COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/function_lengths.py
  --max 80 ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(function_lengths PROPERTIES LABELS "unit")

# --- AddressSanitizer and UndefinedBehaviorSanitizer: a second build in build-sanitize/ with the
# core tests, the fuzz driver, the LAMMPS tests and three decks (tools/sanitize.sh, ~2 minutes)
if(PLANEDEM_HAVE_LAMMPS)
  add_test(NAME sanitize COMMAND ${PROJECT_SOURCE_DIR}/tools/sanitize.sh)
  set_tests_properties(sanitize PROPERTIES LABELS "sanitize" TIMEOUT 1800 RUN_SERIAL TRUE
    ENVIRONMENT "PLANEDEM_BUILD=${CMAKE_BINARY_DIR}")
endif()

# --- the stability suite: stiff and extreme cases through LAMMPS (unittest/stability,
# docs/stability.md), one CTest test per case
if(PLANEDEM_HAVE_LAMMPS)
  execute_process(COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/unittest/stability/stability.py
    --list OUTPUT_VARIABLE stability_cases OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "\n" ";" stability_cases "${stability_cases}")
  foreach(case ${stability_cases})
    add_test(NAME stability_${case}
      COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/unittest/stability/stability.py --case ${case})
    set_tests_properties(stability_${case} PROPERTIES LABELS "stability" TIMEOUT 600)
  endforeach()
endif()
