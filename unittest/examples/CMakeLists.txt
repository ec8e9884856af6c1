# The example decks, run as they are (or shortened where they would take long), each checked
# against the figure it prints. Label: examples. Python checks use Debian's python3 with ASE.
set(root_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
set(lmp ${PROJECT_SOURCE_DIR}/tools/lmp)
set(ex ${PROJECT_SOURCE_DIR}/examples)
set(work ${CMAKE_CURRENT_BINARY_DIR})

# collision: bonds with the default cohesion, bounces without
add_test(NAME example_collision_bonds
  COMMAND timeout 300 ${lmp} -in ${ex}/collision/in.collision -log none -var out ${work})
add_test(NAME example_collision_bounces
  COMMAND timeout 300 ${lmp} -in ${ex}/collision/in.collision -log none -var out ${work}/bounce
          -var c 0)
add_test(NAME example_collision_bounce_dir COMMAND ${CMAKE_COMMAND} -E make_directory ${work}/bounce)
set_tests_properties(example_collision_bounce_dir PROPERTIES FIXTURES_SETUP bounce_dir)
set_tests_properties(example_collision_bounces PROPERTIES FIXTURES_REQUIRED bounce_dir)
set_tests_properties(example_collision_bonds PROPERTIES FIXTURES_SETUP collision_dumps)
set_tests_properties(example_collision_bonds PROPERTIES
  PASS_REGULAR_EXPRESSION "RESULT bonded contacts 1, broken bonds 0" FAIL_REGULAR_EXPRESSION "ERROR")
set_tests_properties(example_collision_bounces PROPERTIES
  PASS_REGULAR_EXPRESSION "RESULT bonded contacts 0," FAIL_REGULAR_EXPRESSION "ERROR")

# beam: the whole deck (it stops once the crack has run through), then its outputs
add_test(NAME example_beam_run
  COMMAND ${CMAKE_COMMAND} -E env ${root_env}
    timeout 600 ${lmp} -in ${ex}/beam/in.beam -log ${work}/beam.log -screen none
    -var out ${work} -var images no)
set_tests_properties(example_beam_run PROPERTIES WORKING_DIRECTORY ${ex}/beam
  FIXTURES_SETUP example_beam TIMEOUT 700)
add_test(NAME example_beam_outputs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_dumps.py ${work} ${work}/beam.log)
set_tests_properties(example_beam_outputs PROPERTIES FIXTURES_REQUIRED example_beam)

set_tests_properties(example_collision_bonds example_collision_bounces example_beam_run
  example_beam_outputs PROPERTIES LABELS "examples")

# tension: with normal springs only, the modulus of a triangular lattice of central springs,
# E = 2 K / sqrt(3) (closed form), within 3%
add_test(NAME example_tension_dir
  COMMAND ${CMAKE_COMMAND} -E make_directory ${work}/tension_lattice)
set_tests_properties(example_tension_dir PROPERTIES FIXTURES_SETUP tension_dir)
add_test(NAME example_tension_lattice
  COMMAND timeout 600 ${lmp} -in ${ex}/tension/in.tension -log none -var tangential no
    -var images no -var out ${work}/tension_lattice)
set_tests_properties(example_tension_lattice PROPERTIES LABELS "examples" TIMEOUT 700
  FIXTURES_REQUIRED tension_dir FIXTURES_SETUP example_tension_lattice
  PASS_REGULAR_EXPRESSION "RESULT lattice formula for normal springs only: [^\n]* ratio (0\\.9[7-9]|1\\.0[0-2])"
  FAIL_REGULAR_EXPRESSION "ERROR")

# tension, the gauge: with normal springs only, the Poisson ratio of a triangular lattice of
# central springs, 1/3 (closed form), within 3% (0.3234 to 0.3433; tools/calibrate.py fits it)
add_test(NAME example_tension_poisson
  COMMAND timeout 600 ${lmp} -in ${ex}/tension/in.tension -log none -var tangential no
    -var images no)
set_tests_properties(example_tension_poisson PROPERTIES LABELS "examples" TIMEOUT 700
  PASS_REGULAR_EXPRESSION "RESULT tension gauge: [^\n]* Poisson ratio 0\\.3(2[4-9]|3|4[0-3])"
  FAIL_REGULAR_EXPRESSION "ERROR")

# collision: the sticking threshold speed against its closed form (docs/model.md), within 0.5%
add_test(NAME example_collision_threshold
  COMMAND timeout 300 ${lmp} -in ${ex}/collision/in.threshold -log none)
set_tests_properties(example_collision_threshold PROPERTIES LABELS "examples"
  PASS_REGULAR_EXPRESSION "RESULT threshold: [^\n]* ratio (0\\.99[5-9]|1\\.00[0-4])"
  FAIL_REGULAR_EXPRESSION "ERROR")

# beam, elastic: midspan deflection under a small static load against Euler-Bernoulli with
# the modulus of examples/tension, within 15% (the issue's criterion)
add_test(NAME example_beam_elastic
  COMMAND timeout 600 ${lmp} -in ${ex}/beam/in.elastic -log none)
set_tests_properties(example_beam_elastic PROPERTIES LABELS "examples" TIMEOUT 700
  PASS_REGULAR_EXPRESSION "RESULT elastic beam: [^\n]* ratio (0\\.(8[5-9]|9[0-9])|1\\.(0[0-9]|1[0-4]))[0-9]*, broken bonds 0"
  FAIL_REGULAR_EXPRESSION "ERROR")

# collision: its dumps through the same readers (2 discs, 1 bond)
add_test(NAME example_collision_outputs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_dumps.py --dumps
    ${work}/discs.dump ${work}/bonds.dump 2)
set_tests_properties(example_collision_outputs PROPERTIES LABELS "examples"
  FIXTURES_REQUIRED collision_dumps)

# brazilian, the quick demo: a crack through the centre (its pattern is chaotic); its dumps
add_test(NAME example_brazilian_run
  COMMAND timeout 600 ${lmp} -in ${ex}/brazilian/in.brazilian -log ${work}/brazilian.log
    -screen none -var out ${work} -var images no)
set_tests_properties(example_brazilian_run PROPERTIES FIXTURES_SETUP example_brazilian TIMEOUT 700)
add_test(NAME example_brazilian_outputs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_dumps.py --brazilian ${work}
    ${work}/brazilian.log)
set_tests_properties(example_brazilian_outputs PROPERTIES FIXTURES_REQUIRED example_brazilian)
set_tests_properties(example_brazilian_run example_brazilian_outputs PROPERTIES LABELS "examples")

# brazilian, quasi-static (in.quasistatic, a 313-disc specimen of D = 0.2 m instead of the
# README's 2000-disc one): it splits along the loaded diameter through the centre, the kinetic
# energy at the peak load is below 1% of the strain energy put in, 1 and 2 ranks build the same
# packing and agree on the peak load within 5%, and jaws twice as slow give the same peak within
# 5% (a rate-dependent, dynamic peak would not)
add_test(NAME example_brazilian_quasistatic
  COMMAND /usr/bin/python3 ${ex}/brazilian/scatter.py --check --D 0.2 --seeds 1 --ranks 2
    --slower 2 --mpiexec ${MPIEXEC_EXECUTABLE} --out ${work}/quasistatic)
set_tests_properties(example_brazilian_quasistatic PROPERTIES LABELS "examples" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "CHECK passed" FAIL_REGULAR_EXPRESSION "FAILED|Traceback|failed")

# beam, quasi-static (in.quasistatic, 40 discs by 8 rows instead of the README's 100 by 10):
# the kinetic energy at the first crack is below 1% of the strain energy put in, 1 and 2 ranks
# build the same packing and agree on the first-crack load within 5%, and an indenter 20 times
# faster breaks the 1% bound or moves the load by more than 5% (the check can fail)
add_test(NAME example_beam_quasistatic
  COMMAND /usr/bin/python3 ${ex}/beam/scatter.py --check --var nx 40 --var ny 8
    --var travelcrack 5e-5 --seeds 1 --ranks 2 --faster 20 --mpiexec ${MPIEXEC_EXECUTABLE}
    --out ${work}/beam_quasistatic)
set_tests_properties(example_beam_quasistatic PROPERTIES LABELS "examples" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "CHECK passed" FAIL_REGULAR_EXPRESSION "FAILED|Traceback|failed")

# collapse: a shortened column (0.06 m x 0.12 m, 0.2 s of flow) of cohesive clay and of sand;
# the clay bonds and runs out less, and no disc gains more than gravity gives; dumps read
foreach(material clay sand)
  add_test(NAME example_collapse_dir_${material}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${work}/collapse_${material})
  set_tests_properties(example_collapse_dir_${material} PROPERTIES
    FIXTURES_SETUP collapse_dir_${material})
  add_test(NAME example_collapse_${material}
    COMMAND timeout 300 ${lmp} -in ${ex}/collapse/in.collapse -log ${work}/collapse_${material}.log
      -screen none -var material ${material} -var W 0.06 -var H 0.12 -var tflow 0.2
      -var images no -var out ${work}/collapse_${material})
  set_tests_properties(example_collapse_${material} PROPERTIES
    FIXTURES_REQUIRED collapse_dir_${material} FIXTURES_SETUP example_collapse TIMEOUT 400
    LABELS "examples")
endforeach()
add_test(NAME example_collapse_outputs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_dumps.py --collapse
    ${work}/collapse_clay ${work}/collapse_clay.log ${work}/collapse_sand ${work}/collapse_sand.log)
set_tests_properties(example_collapse_outputs PROPERTIES LABELS "examples"
  FIXTURES_REQUIRED example_collapse)

# repose: a short pour (300 discs) with and without the rolling moment; every disc comes to
# rest, the heap stands at least 5 diameters high (25 mm; 34 mm seen) and has two flanks whose
# angles lie between 3 and 40 degrees (a heap this small is a mound: 6 to 18 seen)
foreach(rolling yes no)
  add_test(NAME example_repose_dir_${rolling}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${work}/repose_${rolling})
  set_tests_properties(example_repose_dir_${rolling} PROPERTIES
    FIXTURES_SETUP repose_dir_${rolling})
  add_test(NAME example_repose_${rolling}
    COMMAND timeout 300 ${lmp} -in ${ex}/repose/in.repose -log none -var n 300
      -var rolling ${rolling} -var images no -var out ${work}/repose_${rolling})
  set_tests_properties(example_repose_${rolling} PROPERTIES
    FIXTURES_REQUIRED repose_dir_${rolling} FIXTURES_SETUP example_repose_${rolling} TIMEOUT 400
    PASS_REGULAR_EXPRESSION "repose: plane rolling ${rolling}, 300 discs at rest"
    FAIL_REGULAR_EXPRESSION "ERROR" LABELS "examples")
  add_test(NAME example_repose_angle_${rolling}
    COMMAND /usr/bin/python3 ${ex}/repose/angle.py ${work}/repose_${rolling}/repose.final.dump
      "plane rolling ${rolling}" --expect 3 40 --min-height 0.025)
  set_tests_properties(example_repose_angle_${rolling} PROPERTIES LABELS "examples"
    FIXTURES_REQUIRED example_repose_${rolling})
endforeach()

# ---------------------------------------------------------------- accuracy (issue 10)
# bench/accuracy.py --check (docs/accuracy.md): closed-form problems, a few seconds each.
# accuracy_order: the period of a bonded pair oscillating with a fixed contact region (a linear
# spring kn b) converges in dt with an observed order within 1.8-2.2 (velocity Verlet: 2), and
# the region's width stays fixed. accuracy_recommended: at the recommended timestep (0.1 x
# compute pair entry 6; T/kn / 20 per step of prescribed pull-off) the head-on collision's
# duration, peak overlap and rebound speed, the oscillator's period and the pull-off peak force
# are within 1% of their closed forms, and so is the modulus of examples/tension's strip with
# normal springs only (6 rows) against the triangular lattice's 2 K / sqrt(3); its gauge modulus
# within 0.1% of that times the stress convention's closed-form height factor. Both run LAMMPS through ${lmp}; exit status 1 on failure.
foreach(subset order recommended)
  add_test(NAME accuracy_${subset}
    COMMAND timeout 120 /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/accuracy.py
      --check ${subset} --lmp ${lmp})
  set_tests_properties(accuracy_${subset} PROPERTIES LABELS "examples" TIMEOUT 150
    FAIL_REGULAR_EXPRESSION "FAILED|ERROR")
endforeach()
# accuracy_beam (about 20 s): examples/beam's elastic beam with normal springs only at 4 rows
# (bench/accuracy/beam.lmp), at 0.1 and 0.5 x entry 6: no bond breaks and the bonded regions
# stay fixed (linear), the static deflection is the same at both dt (1e-6), and it lies between
# Timoshenko's (Euler-Bernoulli with the lattice's E = 2 K / sqrt(3) and the closed-form shear
# share) and 1.1 times it (the discreteness of 4 rows; docs/accuracy.md, section 5).
add_test(NAME accuracy_beam
  COMMAND timeout 120 /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/accuracy.py
    --check beam --lmp ${lmp})
set_tests_properties(accuracy_beam PROPERTIES LABELS "examples" TIMEOUT 150
  FAIL_REGULAR_EXPRESSION "FAILED|ERROR")
# accuracy_crack (about 40 s idle, 80 s on a busy machine): the beam's first-crack sequence of
# docs/accuracy.md, section 6b, at its three coarsest resolutions: examples/beam/in.quasistatic with
# equal discs at 4, 6 and 8 rows, at the physical height and span of its 10-row beam, on
# frictionless supports. Each first crack is the bottom-row bond at midspan under a quasi-static
# load (E_kin/E_strain below 1%), the flexural strength 3PS/(2h^2) rises with the rows with
# shrinking differences, and their Richardson order in d/h lies within 0.5-2, the limit 0-15% above
# the finest. On the deck's own supports (friction, rolling moments) the differences grow and the
# test fails.
add_test(NAME accuracy_crack
  COMMAND timeout 300 /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/accuracy.py
    --check crack --lmp ${lmp})
set_tests_properties(accuracy_crack PROPERTIES LABELS "examples" TIMEOUT 330
  FAIL_REGULAR_EXPRESSION "FAILED|ERROR")

# ---------------------------------------------------------------- Python (issue 11)
# examples/python: a parameter study through LAMMPS's own Python module, 4 points against the
# closed form of the bond strength (within 1%)
add_test(NAME example_python_strength
  COMMAND timeout 120 ${PROJECT_SOURCE_DIR}/tools/python
    ${PROJECT_SOURCE_DIR}/examples/python/strength_vs_overlap.py --points 4 --check
    --out ${CMAKE_CURRENT_BINARY_DIR}/python_strength)
set_tests_properties(example_python_strength PROPERTIES LABELS "examples" TIMEOUT 150
  FAIL_REGULAR_EXPRESSION "FAILED|ERROR|Traceback")

# ---------------------------------------------------------------- size-independent materials
# (issue 11): the tension strip at 1x and 10x size, the modulus form: the same Young's modulus
# and the same tensile strength (a pull past failure), within 2%
add_test(NAME example_tension_scaled
  COMMAND timeout 300 /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scale_tension.py ${lmp}
    ${ex}/tension/in.tension)
set_tests_properties(example_tension_scaled PROPERTIES LABELS "examples" TIMEOUT 400
  FAIL_REGULAR_EXPRESSION "FAILED|ERROR|Traceback")

# ---------------------------------------------------------------- in-tree build (issue 11)
# planedem compiled into a static LAMMPS without the PLUGIN package (tools/install-into-lammps.sh,
# tools/intree.sh): intree_build brings that build up to date with these sources (tools/test.sh
# has built it; without it the three tests are skipped) and checks that it lists the style and
# has no PLUGIN package; the collision deck then bonds through it, on 1 and 2 ranks.
add_test(NAME intree_build COMMAND ${PROJECT_SOURCE_DIR}/tools/intree.sh --if-built)
set_tests_properties(intree_build PROPERTIES FIXTURES_SETUP intree TIMEOUT 1200
  SKIP_RETURN_CODE 77 ENVIRONMENT "PLANEDEM_BUILD=${CMAKE_BINARY_DIR};PLANEDEM_JOBS=1")
add_test(NAME example_collision_intree_dir COMMAND ${CMAKE_COMMAND} -E make_directory ${work}/intree)
set_tests_properties(example_collision_intree_dir PROPERTIES FIXTURES_SETUP intree_dir)
foreach(np 1 2)
  add_test(NAME example_collision_intree_np${np}
    COMMAND ${CMAKE_COMMAND} -E env ${root_env} PLANEDEM_BUILD=${CMAKE_BINARY_DIR}
      timeout 300 ${MPIEXEC_EXECUTABLE} --oversubscribe -np ${np} ${lmp} --intree
      -in ${ex}/collision/in.collision -log none -var out ${work}/intree -var images no)
  set_tests_properties(example_collision_intree_np${np} PROPERTIES
    FIXTURES_REQUIRED "intree;intree_dir" RESOURCE_LOCK intree_dumps
    PASS_REGULAR_EXPRESSION "RESULT bonded contacts 1, broken bonds 0"
    FAIL_REGULAR_EXPRESSION "ERROR|Loaded [0-9]+ plugins"
    SKIP_REGULAR_EXPRESSION "run PLANEDEM_WITH_INTREE=1 tools/setup.sh first")
endforeach()
set_tests_properties(intree_build example_collision_intree_np1 example_collision_intree_np2
  PROPERTIES LABELS "examples;intree")

# ---------------------------------------------------------------- calibration (issue 11)
# tools/calibrate.py to E = 5e8 Pa, nu = 0.2, tensile strength 1e5 Pa on a short strip (20 x 6
# discs), then an independent check: the deck run on the .plane file alone (its defaults for
# the modulus, a pull of its own rate for the strength) is within 5% of every target
add_test(NAME example_calibrate_run
  COMMAND timeout 300 /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/calibrate.py --E 5e8
    --nu 0.2 --strength 1e5 --nx 20 --lmp ${lmp} --out ${work}/calibrated.plane
    --report ${work}/calibrated.md)
set_tests_properties(example_calibrate_run PROPERTIES LABELS "examples" TIMEOUT 400
  FIXTURES_SETUP example_calibrated FAIL_REGULAR_EXPRESSION "ERROR|Traceback")
add_test(NAME example_calibrate_check
  COMMAND timeout 300 /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_calibration.py ${lmp}
    ${ex}/tension/in.tension ${work}/calibrated.plane --E 5e8 --nu 0.2 --strength 1e5 --nx 20)
set_tests_properties(example_calibrate_check PROPERTIES LABELS "examples" TIMEOUT 400
  FIXTURES_REQUIRED example_calibrated FAIL_REGULAR_EXPRESSION "FAILED|ERROR|Traceback")

# ---------------------------------------------------------------- curves and plots (issue 11)
# The curve files that the runs above write (NAME.curve.dat, no deck is run again), checked by
# check_curves.py, then plotted by tools/plot_curves.py into a PNG: tension, the loading ramp's
# slope is the printed modulus (1%) and the lattice closed form (3%); beam, no bond breaks
# before the RESULT's first crack and the broken beam carries no load; brazilian, the load
# rises while no bond breaks and its peak is the printed one; collapse, the sand's runout
# grows (never 3 diameters below its running maximum) and the clay stays behind it.
set(curves /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_curves.py)
add_test(NAME example_tension_curve COMMAND ${curves} tension ${work}/tension_curve.png
  ${work}/tension_lattice/tension.curve.dat)
set_tests_properties(example_tension_curve PROPERTIES FIXTURES_REQUIRED example_tension_lattice)
add_test(NAME example_beam_curve COMMAND ${curves} beam ${work}/beam_curve.png
  ${work}/beam.curve.dat ${work}/beam.log)
set_tests_properties(example_beam_curve PROPERTIES FIXTURES_REQUIRED example_beam)
add_test(NAME example_brazilian_curve COMMAND ${curves} brazilian ${work}/brazilian_curve.png
  ${work}/brazilian.curve.dat)
set_tests_properties(example_brazilian_curve PROPERTIES FIXTURES_REQUIRED example_brazilian)
add_test(NAME example_collapse_curve COMMAND ${curves} collapse ${work}/collapse_curve.png
  ${work}/collapse_clay/collapse.curve.dat ${work}/collapse_sand/collapse.curve.dat)
set_tests_properties(example_collapse_curve PROPERTIES FIXTURES_REQUIRED example_collapse)
set_tests_properties(example_tension_curve example_beam_curve example_brazilian_curve
  example_collapse_curve PROPERTIES LABELS "examples" TIMEOUT 120
  FAIL_REGULAR_EXPRESSION "FAILED|Traceback")
