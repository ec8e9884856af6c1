find_package(GTest REQUIRED)
include(GoogleTest)

# --- contact-law core, no LAMMPS
add_executable(test_plane_contact core/test_plane_contact.cpp)
target_include_directories(test_plane_contact PRIVATE core)
target_link_libraries(test_plane_contact PRIVATE planedem_core GTest::gtest_main)
gtest_discover_tests(test_plane_contact PROPERTIES LABELS "unit")

if(PLANEDEM_HAVE_LAMMPS)
  add_subdirectory(lammps)
  add_subdirectory(examples)
endif()
