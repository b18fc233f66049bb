# Test suites: unit/ (one file per class), verification/ (closed forms, published benchmarks).
# Labels: "unit" (fast; run under the sanitizer build too) and "verification".
include(GoogleTest)
set(BRASH_TEST_WORK_DIR ${CMAKE_BINARY_DIR}/test-work)
file(MAKE_DIRECTORY ${BRASH_TEST_WORK_DIR})

# The test support: running the program, scratch files (brash_test_core, no HDF5 or VTK), and
# reading histories back (brash_test_support, through brash_h5).
add_library(brash_test_core STATIC support/brash_test_support.cpp)
target_include_directories(brash_test_core PUBLIC support)
target_link_libraries(brash_test_core PUBLIC GTest::gtest GTest::gtest_main)
target_compile_definitions(brash_test_core PUBLIC
  BRASH_EXECUTABLE="$<TARGET_FILE:brash>"
  BRASH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  BRASH_TEST_WORK_DIR="${BRASH_TEST_WORK_DIR}")
add_dependencies(brash_test_core brash)
add_library(brash_test_support STATIC support/history_reading.cpp)
target_link_libraries(brash_test_support PUBLIC brash_test_core brash_h5)

set(BRASH_TEST_ENV "")
if(BRASH_SANITIZE)
  set(BRASH_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/sanitizers/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

# brash_test(NAME LABEL l LIBS lib... SOURCES file...): a test program linking only what it tests.
# Labels (ctest -L takes a regular expression): unit (fast; also run under the sanitizer build),
# verification, and unit_cli / verification_cli for those that start the `brash` program, so
# -L unit, -L verification and -L cli each select what they name.
# `unit_tests` builds the programs of the unit and unit_cli tests alone (the sanitizer build of
# scripts/test.sh builds just these).
add_custom_target(unit_tests)
function(brash_test name)
  cmake_parse_arguments(T "" "LABEL" "LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(T_LABEL MATCHES "^unit")
    add_dependencies(unit_tests ${name})
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  brash_target_defaults(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL} ENVIRONMENT "${BRASH_TEST_ENV}" DISCOVERY_TIMEOUT 60)
endfunction()

brash_test(unit_dem LABEL unit LIBS brash_dem SOURCES
  unit/restitution_map_test.cpp
  unit/contact_kernel_test.cpp
  unit/neighbor_list_test.cpp
  unit/time_step_test.cpp
  unit/bond_rate_test.cpp
  unit/bond_frame_test.cpp
  unit/drift_test.cpp
  unit/bond_batch_test.cpp
  unit/block_schedule_test.cpp)
brash_test(unit_fem LABEL unit LIBS brash_fem SOURCES
  unit/shell_element_test.cpp)
brash_test(unit_fem_mesh LABEL unit_cli LIBS brash_fem brash_test_core SOURCES
  unit/gmsh_mesh_test.cpp)
brash_test(verification_fem LABEL verification LIBS brash_fem SOURCES
  verification/shell_static_test.cpp
  verification/shell_dynamics_test.cpp)
brash_test(unit_coupling LABEL unit LIBS brash_coupling SOURCES
  unit/load_transfer_test.cpp
  unit/waterline_test.cpp
  unit/surface_candidates_test.cpp)
brash_test(verification_coupling LABEL verification LIBS brash_coupling SOURCES
  verification/coupling_test.cpp)
brash_test(verification_coupling_run LABEL verification_cli LIBS brash_app brash_test_support SOURCES
  verification/waterline_run_test.cpp)
brash_test(unit_app LABEL unit LIBS brash_app brash_test_support SOURCES
  unit/scene_reader_test.cpp
  unit/scene_schema_test.cpp
  unit/history_writer_test.cpp
  unit/fuzz_regression_test.cpp
  unit/progress_test.cpp
  unit/reference_values_test.cpp)
brash_test(unit_cli LABEL unit_cli LIBS brash_app brash_test_support SOURCES
  unit/modal_command_test.cpp
  unit/coupled_run_test.cpp
  unit/statistics_test.cpp
  unit/exit_codes_test.cpp
  unit/error_classes_test.cpp
  unit/output_failure_test.cpp
  unit/summary_json_test.cpp
  unit/view_command_test.cpp)
brash_test(verification_dem LABEL verification LIBS brash_dem SOURCES
  verification/restitution_test.cpp
  verification/tangential_test.cpp
  verification/conservation_test.cpp
  verification/cone_law_test.cpp
  verification/rigid_body_test.cpp
  verification/rigid_floe_test.cpp
  verification/periodic_test.cpp
  verification/periodic_bonds_test.cpp
  verification/far_field_wall_test.cpp
  verification/moving_wall_test.cpp
  verification/crushing_test.cpp
  verification/rate_crushing_test.cpp
  verification/cell_rolling_test.cpp
  verification/bond_failure_test.cpp)
brash_test(verification_dem_run LABEL verification_cli LIBS brash_app brash_test_support SOURCES
  verification/chung_ooi_test.cpp
  verification/threads_test.cpp
  verification/extremes/dem_core_test.cpp
  verification/extremes/dem_sweep_test.cpp
  verification/extremes/structure_sweep_test.cpp
  verification/extremes/ice_sweep_test.cpp)
brash_test(verification_ice LABEL verification LIBS brash_app brash_test_support SOURCES
  verification/bonds_test.cpp
  verification/periodic_sheet_test.cpp
  verification/turned_periodic_sheet_test.cpp
  verification/water_test.cpp
  verification/ice_field_test.cpp
  verification/hexagonal_sheet_test.cpp
  verification/recycling_test.cpp
  verification/extrusion_test.cpp
  verification/fitted_front_test.cpp
  verification/kinematic_sides_test.cpp)
brash_test(verification_ice_run LABEL verification_cli LIBS brash_app brash_test_support SOURCES
  verification/calibration_test.cpp
  verification/restart_test.cpp
  verification/rigid_floe_run_test.cpp
  verification/study_test.cpp
  verification/vtk_bonds_test.cpp)
if(BRASH_HAVE_MPI)
  # Study.OverRanksGivesTheSerialStudy runs `mpirun --oversubscribe` (issue 32).
  target_compile_definitions(verification_ice_run PRIVATE BRASH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# The study scripts' statistics (scripts/accuracy_tables.py), with the Debian interpreter that has
# matplotlib (scripts/setup.sh installs it).
add_test(NAME scripts.accuracy_tables COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/accuracy_tables_test.py)
set_tests_properties(scripts.accuracy_tables PROPERTIES LABELS scripts)
add_test(NAME scripts.break_census COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/break_census_test.py)
set_tests_properties(scripts.break_census PROPERTIES LABELS scripts)
# scripts/setup.sh stops before apt would remove a package of the user's (Debian's ParaView).
add_test(NAME scripts.setup_never_removes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/setup_conflict_test.sh)
set_tests_properties(scripts.setup_never_removes PROPERTIES LABELS scripts)
# The Python module (python/, tests/python): pytest with Debian's interpreter.
if(BRASH_PYTHON)
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES LABELS python
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;BRASH=$<TARGET_FILE:brash>")
endif()
# The Debian package installs (into a temporary root) and runs (cmake/Packaging.cmake).
add_test(NAME package.deb_installs_and_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/deb_package_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_VERSION})
set_tests_properties(package.deb_installs_and_runs PROPERTIES LABELS package)

# docs/scenes.md, scenes-ice.md and scenes-structure.md are generated from the scene schema
# (`brash schema --page NAME`): the committed pages must be it.
foreach(page scenes ice structure)
  if(page STREQUAL "scenes")
    set(file ${CMAKE_SOURCE_DIR}/docs/scenes.md)
    set(test_name docs.scenes_md_is_generated)
  else()
    set(file ${CMAKE_SOURCE_DIR}/docs/scenes-${page}.md)
    set(test_name docs.scenes_${page}_md_is_generated)
  endif()
  add_test(NAME ${test_name}
           COMMAND ${CMAKE_COMMAND} -DBRASH=$<TARGET_FILE:brash> -DPAGE=${file} -DNAME=${page}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts/compare_generated.cmake)
  set_tests_properties(${test_name} PROPERTIES LABELS docs_cli)
endforeach()

# The application layer reads as thin drivers: no function in apps/ over 80 lines.
add_test(NAME style.apps_function_lengths
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/function_lengths.py --max 80 ${CMAKE_SOURCE_DIR}/apps ${CMAKE_SOURCE_DIR}/python)
set_tests_properties(style.apps_function_lengths PROPERTIES LABELS style)
