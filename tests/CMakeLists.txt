# The test suite: unit tests, the conformance kit over every plugin, the
# loader's refusals with deliberately broken plugins, CLI end to end, an
# out-of-tree plugin built against the install prefix, and doc freshness.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_subdirectory(example_plugins)
add_subdirectory(bad_plugins)
configure_file(unit/test_paths.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/test_paths.hpp @ONLY)

set(_all_plugins ${KITEWAKE_EXAMPLE_PLUGINS} ${KITEWAKE_BAD_PLUGINS} convection vortex_wake steady_wake dual_kite single_kite ipopt nlopt)

function(kitewake_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE kitewake::framework fmt::fmt GTest::gtest GTest::gmock GTest::gtest_main kitewake_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR}/support)
  add_dependencies(${name} ${_all_plugins})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
endfunction()

kitewake_test(unit_tests unit/dual_test.cpp unit/parameter_spec_test.cpp unit/yaml_config_test.cpp
  unit/vortex_kernels_test.cpp unit/numerics_test.cpp unit/trevisi_test.cpp unit/radau_iia_tableau_test.cpp)
# The commands' private pieces, tested beside the public ones.
kitewake_test(command_unit_tests unit/run_summary_test.cpp unit/sweep_plan_test.cpp unit/homotopy_schedule_test.cpp
  unit/warm_start_test.cpp
  unit/plot_test.cpp)
target_include_directories(command_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/framework/src)
target_link_libraries(command_unit_tests PRIVATE nlohmann_json::nlohmann_json)
# One binary per subject: the loader's refusals, the shipped plugins' physics,
# the simulation commands' engines, the optimal-control transcription.
kitewake_test(plugin_loader_tests integration/plugin_loader_test.cpp)
kitewake_test(plugin_physics_tests integration/wake_plugins_test.cpp integration/dynamics_test.cpp
  integration/dynamics_rows_by_hand_test.cpp)
kitewake_test(simulation_tests integration/probe_test.cpp integration/simulate_test.cpp integration/steady_vs_element_wake_test.cpp)
kitewake_test(ocp_tests integration/ocp_test.cpp integration/nlp_sensitivity_test.cpp
  integration/ocp_wake_vs_periodic_wake_test.cpp integration/ocp_steady_wake_vs_steady_orbit_wake_test.cpp
  integration/ocp_quadrature_test.cpp integration/ocp_loops_test.cpp integration/ocp_window_test.cpp
  integration/ocp_wake_vs_momentum_test.cpp)
target_link_libraries(ocp_tests PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(ocp_tests PRIVATE ${PROJECT_SOURCE_DIR}/framework/src)

add_executable(conformance_tests conformance/conformance_tests.cpp)
target_link_libraries(conformance_tests PRIVATE kitewake::conformance kitewake_warnings)
target_include_directories(conformance_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(conformance_tests ${_all_plugins})
gtest_discover_tests(conformance_tests DISCOVERY_MODE PRE_TEST)

# ---- CLI end to end: exit code and message ----
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/integration/expect.sh)
set(_cfg ${CMAKE_CURRENT_SOURCE_DIR}/integration/configs)
set(_kw $<TARGET_FILE:kitewake>)
set(_it ${CMAKE_CURRENT_SOURCE_DIR}/integration)
set(_finite python3 ${_it}/check_finite.py)
function(cli_test name code regex)
  add_test(NAME cli.${name} COMMAND ${_expect} ${code} ${regex} -- ${ARGN})
endfunction()
cli_test(version 0 "^kitewake ${PROJECT_VERSION}$" ${_kw} --version)
cli_test(help 0 "Validate a scenario or sweep file" ${_kw} --help)
cli_test(no_command 2 "A subcommand is required" ${_kw})
cli_test(unknown_option 2 "--frobnicate" ${_kw} plugins --frobnicate)
cli_test(plugins_lists_the_real_plugins 0 "solver +ipopt +1\\.0\\.0 +/.*kitewake_ipopt\\.so" ${_kw} plugins)
cli_test(describe 0 "\\| `direction` \\| enum: wind, x \\|" ${_kw} describe near)
cli_test(describe_unknown 2 "no plugin named 'nera'. did you mean 'near'\\?" ${_kw} describe nera)
cli_test(check_ok 0 "good.yaml: ok \\(convection = near, solver = ipopt\\)" ${_kw} check ${_cfg}/good.yaml)
cli_test(check_reports_every_error 2
  "typo.yaml:3:3: solver: unknown key 'tl'. did you mean 'tol'\\?.*typo.yaml:4:20: convection: no convection plugin named 'nera'. did you mean 'near'\\?.*typo.yaml:5:1: unknown key 'wake_model'. did you mean 'wake'\\?"
  ${_kw} check ${_cfg}/typo.yaml)
cli_test(check_wrong_kind 2 "wrong_kind.yaml:1:7: wake: 'free' is a convection plugin \\(.*kitewake_convection.so\\), but this slot needs a wake plugin"
  ${_kw} check ${_cfg}/wrong_kind.yaml)
cli_test(check_missing_file 2 "nowhere.yaml: cannot open file" ${_kw} check nowhere.yaml)
cli_test(check_library_not_found 2 "missing_library.yaml:1:20: plugin_libraries: plugin library 'kitewake_nothing.so' not found. tried: .*/kitewake_nothing.so"
  ${_kw} check ${_cfg}/missing_library.yaml)
cli_test(check_locates_a_missing_warm_start 2 "optimize_missing_warm_start.yaml:7:15: optimize.warm_start: .*no_such_solution.json: cannot open file"
  ${_kw} check ${_cfg}/optimize_missing_warm_start.yaml)
cli_test(check_throwing_constructor 2
  "throwing.yaml:1:13: convection: plugin 'throwing' \\(.*kitewake_bad_throwing_constructor.so\\) failed to construct: deliberate failure in the constructor"
  ${_kw} --plugin-path ${KITEWAKE_BAD_PLUGIN_DIR}/throwing_constructor check ${_cfg}/throwing.yaml)
# A library the loader cannot use is reported and skipped by `plugins` (the
# other plugins are listed), and a scenario that needs a plugin from it fails
# with exit 2 naming the library and the reason.
cli_test(plugins_skips_an_abi_mismatch 0 "skipped: plugin library .*kitewake_bad_abi_mismatch.so: ABI mismatch: plugin built for kitewake ABI 999.*solver +ipopt"
  ${_kw} --plugin-path ${KITEWAKE_BAD_PLUGIN_DIR}/abi_mismatch plugins)
cli_test(check_names_the_library_a_plugin_failed_in 2
  "needs_bad_plugin.yaml:3:13: convection: no convection plugin named 'other_string_abi'.*plugin libraries that could not be loaded: plugin library .*kitewake_bad_string_abi_mismatch.so: ABI mismatch: the plugin was built with the other libstdc\\+\\+ string ABI"
  ${_kw} --plugin-path ${KITEWAKE_BAD_PLUGIN_DIR}/string_abi_mismatch check ${_cfg}/needs_bad_plugin.yaml)
cli_test(check_ipopt_rejects_option 2 "option 'mu_inti' = 0.01 is rejected by Ipopt"
  ${_kw} check ${_cfg}/ipopt_bad_option.yaml)
cli_test(check_ipopt_refuses_a_missing_hsl 2 "linear_solver: ma57 needs libhsl.so, which cannot be loaded"
  ${_kw} check ${_cfg}/ipopt_hsl_missing.yaml)
cli_test(check_ipopt_refuses_metis 2 "mumps_pivot_order: metis: Debian's MUMPS is built without METIS"
  ${_kw} check ${_cfg}/ipopt_metis.yaml)
# The ordering asked for is the one MUMPS uses (its own report, INFOG(7)).
# (PORD's fallback on tiny KKT systems is what lets the solver tests'
# three-row problems run at all: PORD would end the process there.)
add_test(NAME ipopt.mumps_ordering_reaches_mumps
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/mumps_ordering_reaches_mumps.sh ${_kw}
    $<TARGET_FILE:mumps_call_counter> ${_cfg}/optimize_small_ipopt.yaml ${CMAKE_CURRENT_BINARY_DIR}/mumps_ordering)
cli_test(conformance_kit_fails_on_wrong_derivatives 1 "FAILED.*wake/wrong_derivative.element_velocity_scalar_types_and_derivatives"
  $<TARGET_FILE:kitewake-conformance> --plugin-path ${KITEWAKE_BAD_PLUGIN_DIR}/wrong_derivative
  --only-plugin-path --gtest_brief=1)
# A core factor whose derivative is lost only near the element (values right
# everywhere): caught by the kit's samples near the element and its
# filaments, under either of the two names the library gives it (the samples
# do not depend on the plugin's name).
cli_test(conformance_kit_fails_on_a_dropped_core_derivative 1
  "FAILED.*wake/dropped_core_derivative.element_velocity_scalar_types_and_derivatives.*FAILED.*wake/renamed_copy.element_velocity_scalar_types_and_derivatives"
  $<TARGET_FILE:kitewake-conformance> --plugin-path ${KITEWAKE_BAD_PLUGIN_DIR}/dropped_core_derivative
  --only-plugin-path --gtest_brief=1)
# A failed derivative prints both values with %g, the absolute and relative
# error and the tolerance, a few times per check and then a count (a wrong
# derivative repeats at every sample: 5,650 disagreements here).
add_test(NAME cli.conformance_kit_prints_a_few_disagreements_and_a_count
  COMMAND sh -c "\"$1\" --plugin-path \"$2\" --only-plugin-path > \"$3\" 2>&1; test $? -eq 1 && grep -q 'AD 0, finite differences .* (absolute error .*, relative error .*, tolerance 1e-05)' \"$3\" && grep -q 'and [0-9]* more disagreements of this check not shown' \"$3\" && test $(grep -c 'finite differences' \"$3\") -le 10 && test $(wc -c < \"$3\") -lt 20000" _
    $<TARGET_FILE:kitewake-conformance> ${KITEWAKE_BAD_PLUGIN_DIR}/wrong_derivative ${CMAKE_CURRENT_BINARY_DIR}/kit_wrong_derivative.txt)
# A model that passes every value and derivative check but ignores an input
# the optimizer gives it: a carried setting (the dynamics), the orbit's wing
# speed ratio (a steady wake).
cli_test(conformance_kit_fails_a_dynamics_model_that_ignores_a_carried_setting 1
  "FAILED.*dynamics/ignores_carried_setting.carried_settings_change_the_residual"
  $<TARGET_FILE:kitewake-conformance> --plugin-path ${KITEWAKE_BAD_PLUGIN_DIR}/ignores_carried_setting
  --only-plugin-path --gtest_brief=1)
cli_test(conformance_kit_fails_a_steady_wake_that_ignores_the_speed_ratio 1
  "FAILED.*wake/ignores_speed_ratio.steady_induction_at_the_equilibrium_speed_ratio_is_the_equilibrium"
  $<TARGET_FILE:kitewake-conformance> --plugin-path ${KITEWAKE_BAD_PLUGIN_DIR}/ignores_speed_ratio
  --only-plugin-path --gtest_brief=1)
# An age threshold declared as a plain real in seconds instead of with
# ParameterSpec::age: optimize would compare periods against seconds.
cli_test(conformance_kit_fails_an_age_threshold_in_seconds 1
  "FAILED.*wake/age_in_seconds.age_thresholds_are_declared_as_ages"
  $<TARGET_FILE:kitewake-conformance> --plugin-path ${KITEWAKE_BAD_PLUGIN_DIR}/age_in_seconds
  --only-plugin-path --gtest_brief=1)
# A core that grows with WakeElement::age in a model that does not declare
# reads_element_age(): optimize would drop its derivative by T.
cli_test(conformance_kit_fails_an_undeclared_element_age 1
  "FAILED.*wake/undeclared_age.element_age_is_read_only_when_declared"
  $<TARGET_FILE:kitewake-conformance> --plugin-path ${KITEWAKE_BAD_PLUGIN_DIR}/undeclared_age
  --only-plugin-path --gtest_brief=1)
# The parameter sets the kit checks: each real at the closed ends of its range
# (hybrid's separation of one span, the dual kite without wind) and the
# author's own sets; a set of the author's that the plugin rejects fails the
# kit (a set the kit made up is only noted); a malformed set is bad input.
cli_test(conformance_kit_lists_range_ends_and_the_authors_sets 0
  "dual_kite: wind_speed = 0 \\(lower end of its range\\).*hybrid: separation_factor = 1 \\(upper end of its range\\).*hybrid: --parameters 'hybrid core_radius=2'"
  $<TARGET_FILE:kitewake-conformance> --plugin dual_kite --plugin hybrid --parameters "hybrid core_radius=2"
  --list-parameter-sets)
cli_test(conformance_kit_fails_an_authors_set_the_plugin_rejects 1
  "hybrid at --parameters 'hybrid near_wake_time=1 own_loop_time=0.5': .*own_loop_time \\(T_A\\) must be at least near_wake_time"
  $<TARGET_FILE:kitewake-conformance> --plugin hybrid --parameters "hybrid near_wake_time=1 own_loop_time=0.5"
  --gtest_brief=1 --gtest_filter=wake/hybrid.shedding*)
cli_test(conformance_kit_refuses_a_malformed_parameter_set 2
  "--parameters 'hybrid core_radius': 'core_radius' is not KEY=VALUE"
  $<TARGET_FILE:kitewake-conformance> --plugin hybrid --parameters "hybrid core_radius")

# ---- plugins link the SDK, never the engine ----
add_test(NAME plugins.link_only_the_sdk
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/links_only_the_sdk.sh
    $<TARGET_FILE:convection> $<TARGET_FILE:vortex_wake> $<TARGET_FILE:steady_wake> $<TARGET_FILE:dual_kite>
    $<TARGET_FILE:single_kite> $<TARGET_FILE:ipopt> $<TARGET_FILE:nlopt>)

# ---- docs/plugins/*.md are what the generator writes ----
add_test(NAME docs.plugin_pages_are_current
  COMMAND sh -c "rm -rf \"$1\" && \"$2\" docs --out \"$1\" && diff -ru \"$3\" \"$1\"" _
    ${CMAKE_CURRENT_BINARY_DIR}/docs_check ${_kw} ${PROJECT_SOURCE_DIR}/docs/plugins)

# ---- an out-of-tree plugin against the install prefix ----
add_test(NAME install.out_of_tree_plugin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/out_of_tree.sh
    ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/out_of_tree)
set_tests_properties(install.out_of_tree_plugin PROPERTIES TIMEOUT 600)
add_subdirectory(benchmarks)

# ---- kitewake probe end to end ----
set(_ex ${PROJECT_SOURCE_DIR}/models/examples)
cli_test(probe_circle_example 0 "wrote .*probe_circle.csv"
  ${_kw} probe ${_ex}/probe_circle.yaml --points ${_ex}/probe_points.csv --out ${CMAKE_CURRENT_BINARY_DIR}/probe_circle.csv)
cli_test(probe_needs_points 2 "--points is required" ${_kw} probe ${_ex}/probe_circle.yaml --out x.csv)
cli_test(probe_malformed_points 2 "bad_points.csv:3:3: column 'y': 'oops' is not a finite number"
  ${_kw} probe ${_ex}/probe_circle.yaml --points ${_cfg}/bad_points.csv --out ${CMAKE_CURRENT_BINARY_DIR}/never.csv)
cli_test(check_reports_what_a_probe_trajectory_needs 2
  "probe_trajectory_incomplete.yaml:3:3: probe.period: required with a trajectory.*probe.wind: required with a trajectory.*probe.history: required with a trajectory.*probe: wake: required with a trajectory.*probe: convection: required with a trajectory"
  ${_kw} check ${_cfg}/probe_trajectory_incomplete.yaml)
cli_test(probe_without_section 2 "good.yaml: no 'probe:' section"
  ${_kw} probe ${_cfg}/good.yaml --points ${_ex}/probe_points.csv --out ${CMAKE_CURRENT_BINARY_DIR}/never.csv)

# ---- kitewake steady end to end ----
set(_tv ${PROJECT_SOURCE_DIR}/models/trevisi)
# Paper T Fig. 15: each model's glide ratio equal to its earlier output, the
# table docs/validation.md prints beside the QBlade values (the QBlade column
# itself is paper T's); App. B's ordering (implicit closure below Gaunaa above
# C_L = 0.4, a published statement) in Fig. 15 and B1-B7, with the values
# quoted at C_L = 1.4 for Fig. 15, B2, B4 and B6 (earlier output again).
add_test(NAME cli.steady_fig15_equals_its_earlier_output_and_paper_t_ordering
  COMMAND sh -c "\"$1\" steady \"$2\" --out \"$3\" && test -s \"$3/glide_ratio.png\" && python3 \"$4/check_finite.py\" \"$3/steady.csv\" \"$3/reference.csv\" && python3 \"$4/check_steady.py\" fig15 \"$3\" && python3 \"$4/check_steady.py\" appendix_b \"$3\" 14.04 15.45" _
    ${_kw} ${_tv}/fig15.yaml ${CMAKE_CURRENT_BINARY_DIR}/steady_fig15 ${_it})
foreach(case b1 b2 b3 b4 b5 b6 b7)
  set(_values "")
  set(_what keeps_paper_t_ordering)
  if(case STREQUAL "b2")
    set(_values 12.73 14.60)
  elseif(case STREQUAL "b4")
    set(_values 9.41 11.28)
  elseif(case STREQUAL "b6")
    set(_values 8.34 10.71)
  endif()
  if(_values)
    set(_what keeps_paper_t_ordering_and_equals_its_earlier_output)
  endif()
  add_test(NAME cli.steady_${case}_${_what}
    COMMAND sh -c "\"$1\" steady \"$2\" --out \"$3\" && python3 \"$4/check_finite.py\" \"$3/steady.csv\" && python3 \"$4/check_steady.py\" appendix_b \"$3\" $5 $6" _
      ${_kw} ${_tv}/${case}.yaml ${CMAKE_CURRENT_BINARY_DIR}/steady_${case} ${_it} ${_values})
endforeach()
# The scenario's own steady wake (`wake: gaunaa`) runs that plugin: its glide
# ratios are the Gaunaa column of paper T's comparison on the same wing (the
# same plugin through the two paths of the command: equal to round-off), and
# an element wake is refused at its key.
add_test(NAME cli.steady_with_the_scenarios_wake_runs_that_model
  COMMAND sh -c "\"$1\" steady \"$2\" --out \"$4/selected\" > /dev/null && \"$1\" steady \"$3\" --out \"$4/comparison\" > /dev/null && test -s \"$4/selected/glide_ratio.png\" && python3 -c \"import csv,sys; a=list(csv.DictReader(open(sys.argv[1]))); b=list(csv.DictReader(open(sys.argv[2]))); d=max(abs(float(x['G'])-float(y['G_gaunaa'])) for x,y in zip(a,b)); print(len(a), d); sys.exit(0 if len(a)==len(b)==29 and d<=1e-12 else 1)\" \"$4/selected/steady.csv\" \"$4/comparison/steady.csv\"" _
    ${_kw} ${_cfg}/steady_gaunaa.yaml ${_tv}/fig15.yaml ${CMAKE_CURRENT_BINARY_DIR}/steady_selected)
cli_test(check_steady_refuses_an_element_wake 2 "steady_element_wake.yaml:2:7: wake: 'hybrid' is an element wake model.*steady needs a steady wake"
  ${_kw} check ${_cfg}/steady_element_wake.yaml)
cli_test(check_steady_lists 2 "steady_bad_lists.yaml:6:22: steady.lift_coefficients: give exactly one of.*steady_bad_lists.yaml:7:27: steady.lift_coefficient_range: expected .first > 0, last > first.*steady_bad_lists.yaml:8:14: steady.reference: expected pairs"
  ${_kw} check ${_cfg}/steady_bad_lists.yaml)
cli_test(steady_rejects_nonpositive_cl 2 "steady_bad.yaml:3:26: steady.inverse_turning_ratio: 1.2 is out of range \\(0, 1\\).*steady_bad.yaml:4:22: steady.lift_coefficients: element 1: 0 is out of range \\(0, inf\\)"
  ${_kw} steady ${_cfg}/steady_bad.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/never)

# ---- kitewake simulate end to end ----
# The dual kite's circular orbit: wing 2 is wing 1 half a period later, so
# their mean induced velocities and loads agree (we get 8e-10 relative).
add_test(NAME cli.simulate_dual_kite_circle
  COMMAND sh -c "\"$1\" simulate \"$2\" --out \"$3\" && for f in induced_velocity.png loads.png; do test -s \"$3/$f\" || exit 1; done && grep -q 'DATASET POLYDATA' \"$3/wake.vtk\" && python3 \"$4/check_finite.py\" \"$3/timeseries.csv\" && python3 \"$4/check_simulate.py\" symmetry \"$3\" 3e-9" _
    ${_kw} ${_ex}/simulate_dual_kite_circle.yaml ${CMAKE_CURRENT_BINARY_DIR}/simulate_circle ${_it})
# The field map: 41 x 41 points, every induction factor finite (its values
# are the periodic wake's, asserted at the wings by the tests above).
add_test(NAME cli.simulate_field_map
  COMMAND sh -c "\"$1\" simulate \"$2\" --out \"$3\" && for f in field.vtk field.png summary.json; do test -s \"$3/$f\" || exit 1; done && grep -q 'DIMENSIONS 41 41 1' \"$3/field.vtk\" && test \"$(wc -l < \"$3/field.csv\")\" -eq 1682 && python3 \"$4/check_finite.py\" \"$3/field.csv\"" _
    ${_kw} ${_ex}/simulate_field_map.yaml ${CMAKE_CURRENT_BINARY_DIR}/simulate_field ${_it})
# A steady wake on a prescribed circle (periodic_orbit): the loop's operating
# point and Gaunaa's far-wake induction against the closed form; we get 1.6e-6
# (the periodic spline's derivative of 64 samples, in lambda).
add_test(NAME cli.simulate_steady_wake_on_a_circle
  COMMAND sh -c "\"$1\" simulate \"$2\" --out \"$3\" && test -s \"$3/loads.png\" && python3 \"$4/check_simulate.py\" steady \"$3\" 5e-6" _
    ${_kw} ${_cfg}/simulate_steady_circle.yaml ${CMAKE_CURRENT_BINARY_DIR}/simulate_steady ${_it})
cli_test(simulate_reports_missing_keys 2 "simulate: missing required key 'period' .required when mode is periodic_orbit.*missing required key 'near_wake_cutoff'.*simulate: convection: required for simulate mode periodic_orbit with the element wake .vortex_loop."
  ${_kw} simulate ${_cfg}/simulate_bad.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/never)
# The wake marched from a vortex-free start against the periodic wake over the
# last of 6.5 periods (we get 0.00102 |u_inf|).
add_test(NAME cli.simulate_wake_buildup
  COMMAND sh -c "\"$1\" simulate \"$2\" --out \"$3\" && test -s \"$3/buildup.png\" && python3 \"$4/check_finite.py\" \"$3/buildup.csv\" && python3 \"$4/check_simulate.py\" buildup \"$3\" 0.002 && python3 \"$4/check_simulate.py\" series \"$3\" 40" _
    ${_kw} ${_ex}/simulate_wake_buildup.yaml ${CMAKE_CURRENT_BINARY_DIR}/simulate_buildup ${_it})
# 20 s of the DAE with its wake: one element per wake step (20 / 0.02 = 1000),
# to the end time, and the tether-length drift at round-off (we get 4.5e-13 m).
add_test(NAME cli.simulate_time_marching
  COMMAND sh -c "\"$1\" simulate \"$2\" --out \"$3\" && test -s \"$3/timeseries.png\" && python3 \"$4/check_finite.py\" \"$3/timeseries.csv\" && python3 \"$4/check_simulate.py\" marching \"$3\" 1e-12 20 && python3 \"$4/check_simulate.py\" series \"$3\" 40" _
    ${_kw} ${_ex}/single_kite_marching.yaml ${CMAKE_CURRENT_BINARY_DIR}/simulate_marching ${_it})
cli_test(simulate_inconsistent_initial_state 2 "simulate.initial_state: the initial state violates length_error by"
  ${_kw} simulate ${_cfg}/simulate_inconsistent.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/never)
cli_test(simulate_unknown_initial_state_name 2 "simulate.initial_state: 'qx' is neither a state nor a parameter of single_kite"
  ${_kw} simulate ${_cfg}/simulate_unknown_state.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/never)
cli_test(simulate_zero_airspeed 2 "simulate.initial_state: no consistent start: t = 0 s: the model's residual is not finite at this state \\(e.g. zero airspeed"
  ${_kw} simulate ${_cfg}/simulate_zero_airspeed.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/never)

# ---- kitewake optimize end to end ----
# Paper B Table 4, no-induction column: each quantity and E (Eq. 61) within
# the bounds of check_summary.py (we get E = 0.22 %).
add_test(NAME cli.optimize_ni_reproduces_table4
  COMMAND sh -c "\"$1\" optimize \"$2\" --out \"$3\" && for f in solution.json orbit.png; do test -s \"$3/$f\" || exit 1; done && python3 ${_it}/check_finite.py \"$3/trajectory.csv\" \"$3/orbit.csv\" \"$3/controls.csv\" && python3 \"$4\" \"$3/summary.json\" ni" _
    ${_kw} ${PROJECT_SOURCE_DIR}/models/dual_kite_paper_ni.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_ni
    ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_summary.py)
set_tests_properties(cli.optimize_ni_reproduces_table4 PROPERTIES TIMEOUT 600)
cli_test(optimize_window_too_wide 2 "optimize_bad_window.yaml:8:22: optimize.window_neighbours: N_f = 8: the window 2 N_f . 1 = 17 is wider than the 16"
  ${_kw} optimize ${_cfg}/optimize_bad_window.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/optimize_bad)
cli_test(check_refuses_an_even_loop_count_with_role_reversal 2 "optimize_loops_even_role_reversal.yaml:7:21: optimize.loops_per_period: K = 2: role reversal swaps the wings after half the period"
  ${_kw} check ${_cfg}/optimize_loops_even_role_reversal.yaml)
# `check` runs what the command checks before it computes: the same error,
# at the same place, without solving.
cli_test(check_catches_what_optimize_rejects 2 "optimize_bad_window.yaml:8:22: optimize.window_neighbours: N_f = 8: the window 2 N_f . 1 = 17 is wider than the 16"
  ${_kw} check ${_cfg}/optimize_bad_window.yaml)
cli_test(check_refuses_a_window_edge_that_does_not_fit_the_loop 2 "optimize_bad_window_edge.yaml:11:16: optimize.window_edge: e = 9 element spacings .3 window intervals.: the continuous window's edge must lie in"
  ${_kw} check ${_cfg}/optimize_bad_window_edge.yaml)
cli_test(check_refuses_a_window_edge_of_the_discrete_window 2 "optimize_window_edge_discrete.yaml:9:16: optimize.window_edge: applies only when window is continuous, not discrete"
  ${_kw} check ${_cfg}/optimize_window_edge_discrete.yaml)
cli_test(check_rejects_a_key_of_another_mode 2 "simulate_wrong_mode.yaml:7:12: simulate.samples: applies only when mode is periodic_orbit or wake_buildup, not time_marching.*time_marching with a wake needs both"
  ${_kw} check ${_cfg}/simulate_wrong_mode.yaml)
cli_test(check_catches_what_simulate_rejects 2 "simulate_bad.yaml.*convection: required"
  ${_kw} check ${_cfg}/simulate_bad.yaml)

# ---- inputs that are not regular files of bounded size, outputs that cannot be ----
cli_test(check_refuses_an_empty_file 2 "empty.yaml: the file is empty"
  ${_kw} check ${_cfg}/empty.yaml)
cli_test(probe_refuses_a_fifo 2 "points.fifo: is a FIFO. an input must be a regular file"
  sh -c "rm -f \"$3/points.fifo\" && mkdir -p \"$3\" && mkfifo \"$3/points.fifo\" && exec timeout 60 \"$1\" probe \"$2\" --points \"$3/points.fifo\" --out \"$3/u.csv\"" _
  ${_kw} ${PROJECT_SOURCE_DIR}/models/examples/probe_circle.yaml ${CMAKE_CURRENT_BINARY_DIR}/probe_fifo)
cli_test(probe_refuses_a_device 2 "/dev/zero: is a character device. an input must be a regular file"
  timeout 60 ${_kw} probe ${PROJECT_SOURCE_DIR}/models/examples/probe_circle.yaml --points /dev/zero --out ${CMAKE_CURRENT_BINARY_DIR}/probe_device.csv)
cli_test(probe_refuses_an_unbounded_line 2 "long_line.csv:2: a line of 2097160 bytes, more than the 1024 KiB a line may have"
  sh -c "mkdir -p \"$3\" && printf 'x,y,z\\n' > \"$3/long_line.csv\" && head -c 2097156 /dev/zero | tr '\\000' 1 >> \"$3/long_line.csv\" && printf ',0,0\\n' >> \"$3/long_line.csv\" && exec \"$1\" probe \"$2\" --points \"$3/long_line.csv\" --out \"$3/u.csv\"" _
  ${_kw} ${PROJECT_SOURCE_DIR}/models/examples/probe_circle.yaml ${CMAKE_CURRENT_BINARY_DIR}/probe_long_line)
cli_test(optimize_refuses_an_output_path_under_a_file 2 "--out .*good.yaml/out: cannot create the directory: Not a directory"
  ${_kw} optimize ${PROJECT_SOURCE_DIR}/models/dual_kite_paper_ni.yaml --out ${_cfg}/good.yaml/out)
add_test(NAME cli.optimize_failed_solve_keeps_last_iterate
  COMMAND sh -c "\"$1\" optimize \"$2\" --out \"$3\"; rc=$?; test $rc -eq 1 && grep -q '\"status\": \"iteration_limit\"' \"$3/summary.json\" && test -s \"$3/solution.json\"" _
    ${_kw} ${_cfg}/optimize_iteration_limit.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_limit)
set_tests_properties(cli.optimize_ni_reproduces_table4 PROPERTIES FIXTURES_SETUP optimized_ni)
# The optimizer's orbit.csv is `kitewake simulate` input (issue 5).
add_test(NAME cli.simulate_optimized_orbit
  COMMAND sh -c "mkdir -p \"$3/a/b\" && cp \"$2\" \"$3/a/b/\" && \"$1\" simulate \"$3/a/b/simulate_optimized_orbit.yaml\" --out \"$3/out\" && python3 ${_it}/check_finite.py \"$3/out/timeseries.csv\"" _
    ${_kw} ${_cfg}/simulate_optimized_orbit.yaml ${CMAKE_CURRENT_BINARY_DIR}/simulate_optimized)
set_tests_properties(cli.simulate_optimized_orbit PROPERTIES FIXTURES_REQUIRED optimized_ni)

# Paper B Table 4, hybrid column, reference discretization (Table 3): each
# quantity and E of Eq. 61 without the undetermined d_t within the bounds of
# check_summary.py (we get 4.87 %); about 15 s on 2 cores.
add_test(NAME cli.optimize_hybrid_reference_reproduces_table4
  COMMAND sh -c "\"$1\" optimize \"$2\" --out \"$3\" && for f in solution.json orbit.png orbit_3d.png induced_velocity.png; do test -s \"$3/$f\" || exit 1; done && python3 ${_it}/check_finite.py \"$3/trajectory.csv\" \"$3/orbit.csv\" && python3 \"$4\" \"$3/summary.json\" hybrid" _
    ${_kw} ${PROJECT_SOURCE_DIR}/models/dual_kite_paper_ref.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_ref
    ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_summary.py)
set_tests_properties(cli.optimize_hybrid_reference_reproduces_table4 PROPERTIES TIMEOUT 1200 FIXTURES_SETUP optimized_ref)
# Paper B's code's modelling choices together (separation 0.8 b, no core,
# convection along the wind, N_d + 1 copies, bounds at the interval ends)
# against Table 4's hybrid column: E without d_t 2.57 % (our reference's
# 4.87 %), l_s +2.3 % (+4.7 %); bounds in check_summary.py.
add_test(NAME cli.optimize_paper_code_choices_close_the_gap_to_table4
  COMMAND sh -c "\"$1\" optimize \"$2\" --out \"$3\" > /dev/null && python3 \"$4\" \"$3/summary.json\" paper_code" _
    ${_kw} ${PROJECT_SOURCE_DIR}/models/dual_kite_paper_code.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_paper_code
    ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_summary.py)
set_tests_properties(cli.optimize_paper_code_choices_close_the_gap_to_table4 PROPERTIES TIMEOUT 1200)
# Case A (Table 3) against our reference: E < 5 % (paper B Sect. 6.2; we get 3.41 %).
add_test(NAME cli.optimize_case_a_within_5_percent_of_reference
  COMMAND sh -c "\"$1\" optimize \"$2\" --out \"$3\" && python3 \"$4\" \"$3/summary.json\" \"$5/summary.json\"" _
    ${_kw} ${PROJECT_SOURCE_DIR}/models/dual_kite_paper_a.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_a
    ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_summary.py ${CMAKE_CURRENT_BINARY_DIR}/optimize_ref)
set_tests_properties(cli.optimize_case_a_within_5_percent_of_reference PROPERTIES TIMEOUT 1200 FIXTURES_REQUIRED optimized_ref)
# The solution file is a warm start: from the NI optimum, at most 2 Ipopt
# iterations (we get 1) to the same optimum.
add_test(NAME cli.optimize_warm_start_from_solution
  COMMAND sh -c "mkdir -p \"$3/a/b\" && cp \"$2\" \"$3/a/b/\" && \"$1\" optimize \"$3/a/b/optimize_warm_start.yaml\" --out \"$3/out\" && python3 -c \"import json,sys; s=json.load(open(sys.argv[1])); print(s['iterations']); sys.exit(0 if s['iterations'] <= 2 else 1)\" \"$3/out/summary.json\" && python3 \"$4\" \"$3/out/summary.json\" ni && python3 \"$4\" \"$3/out/summary.json\" \"$5/summary.json\" 1e-6" _
    ${_kw} ${_cfg}/optimize_warm_start.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_warm ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_summary.py
    ${CMAKE_CURRENT_BINARY_DIR}/optimize_ni)
set_tests_properties(cli.optimize_warm_start_from_solution PROPERTIES FIXTURES_REQUIRED optimized_ni)
# The nlopt backend (SLSQP) on a small NI problem finds Ipopt's optimum
# (same problem, two solvers: the average tether force agrees to 1e-8; we
# get 3.4e-9).
add_test(NAME cli.optimize_small_nlopt_agrees_with_ipopt
  COMMAND sh -c "\"$1\" optimize \"$2\" --out \"$4/nlopt\" && \"$1\" optimize \"$3\" --out \"$4/ipopt\" && python3 -c \"import json,sys; a=json.load(open(sys.argv[1]))['avg_tether_force_N']; b=json.load(open(sys.argv[2]))['avg_tether_force_N']; print(a, b); sys.exit(0 if abs(a-b) <= 1e-8*abs(b) else 1)\" \"$4/nlopt/summary.json\" \"$4/ipopt/summary.json\"" _
    ${_kw} ${_cfg}/optimize_small_nlopt.yaml ${_cfg}/optimize_small_ipopt.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_small)
set_tests_properties(cli.optimize_small_nlopt_agrees_with_ipopt PROPERTIES TIMEOUT 900)

# ---- kitewake sweep ----
# The same table from local workers, `mpirun -np 1` and `-np 3`, a resumed
# run and an interrupted one finished on another rank count (the script says
# how); the warm starts as measured (12 against 139 and 25 against 142
# iterations; bounds 0.2x and 0.4x).
add_test(NAME cli.sweep_schedulers_and_resume_agree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/sweep_schedulers_agree.sh ${_kw} ${_cfg}/sweep_small.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/sweep_small ${CMAKE_CURRENT_SOURCE_DIR}/integration/compare_sweeps.py)
set_tests_properties(cli.sweep_schedulers_and_resume_agree PROPERTIES TIMEOUT 600)
# On MPI, a case whose process is killed and a worker rank killed mid-case
# are reported, re-queued once and finished (the script says how).
add_test(NAME cli.sweep_mpi_survives_a_killed_case_and_a_lost_rank
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/sweep_mpi_kill.sh ${_kw} ${_cfg}/sweep_mpi_kill.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi_kill ${CMAKE_CURRENT_SOURCE_DIR}/integration/compare_sweeps.py)
set_tests_properties(cli.sweep_mpi_survives_a_killed_case_and_a_lost_rank PROPERTIES TIMEOUT 600)
# One at a time: the base at the default wind (11.98 m/s), then 10 and 9 m/s;
# 10 starts from the base and 9 from 10 (we get 41 iterations against the
# base's 199, and 15 against 41). In the cartesian sweep above, 12 m/s starts
# from 10 m/s in 12 iterations against 139 (N = 2) and 25 against 142 (N = 3).
add_test(NAME cli.sweep_warm_start_chain
  COMMAND sh -c "rm -rf \"$3\" && \"$1\" sweep \"$2\" --out \"$3\" --workers 2 && python3 \"$4\" --expect-warm 1:0:0.4,2:1:0.75 \"$3/results.csv\"" _
    ${_kw} ${_cfg}/sweep_chain.yaml ${CMAKE_CURRENT_BINARY_DIR}/sweep_chain ${CMAKE_CURRENT_SOURCE_DIR}/integration/compare_sweeps.py)
# With optimize.flat_directions a sweep's results.csv has a column flat_NAME
# per quantity: the single kite's tether length and diameter non-positive at
# these maxima, T empty (at its lower bound).
add_test(NAME cli.sweep_carries_the_flat_directions
  COMMAND sh -c "rm -rf \"$3\" && \"$1\" sweep \"$2\" --out \"$3\" --workers 2 > /dev/null && python3 -c \"import csv, sys; rows = list(csv.DictReader(open(sys.argv[1]))); print([(r['flat_T'], r['flat_l'], r['flat_d']) for r in rows]); ok = len(rows) == 2 and all(r['flat_T'] == '' and float(r['flat_l']) < 0 and float(r['flat_d']) < 0 for r in rows); sys.exit(0 if ok else 1)\" \"$3/results.csv\"" _
    ${_kw} ${_cfg}/sweep_flat.yaml ${CMAKE_CURRENT_BINARY_DIR}/sweep_flat)
# A sweep killed with SIGKILL takes its running cases with it.
add_test(NAME cli.sweep_killed_takes_its_cases_along
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/sweep_killed.sh ${_kw} ${_cfg}/sweep_long.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/sweep_killed)
cli_test(sweep_unknown_key 2 "2 case.s. are not valid scenarios.*case 1 .dynamics.wind_sped=10.: .*unknown key 'wind_sped'. did you mean 'wind_speed'"
  ${_kw} sweep ${_cfg}/sweep_bad_key.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad)
# The single-kite case with its own hybrid wake solves, and the wake costs
# force against the same problem without induction (momentum theory: the
# axial induction lowers the wind the kite works with); we get -2.37 %.
add_test(NAME cli.optimize_single_kite_hybrid_wake_costs_force
  COMMAND sh -c "\"$1\" optimize \"$2\" --out \"$3/wake\" && sed 's/  induction: true/  induction: false/' \"$2\" > \"$3/ni.yaml\" && \"$1\" optimize \"$3/ni.yaml\" --out \"$3/ni\" && python3 -c \"import json,sys; w=json.load(open(sys.argv[1]))['avg_tether_force_N']; n=json.load(open(sys.argv[2]))['avg_tether_force_N']; print(w, n, (w-n)/n); sys.exit(0 if -0.035 < (w-n)/n < -0.015 else 1)\" \"$3/wake/summary.json\" \"$3/ni/summary.json\"" _
    ${_kw} ${PROJECT_SOURCE_DIR}/models/single_kite_hybrid.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_single_kite)
set_tests_properties(cli.optimize_single_kite_hybrid_wake_costs_force PROPERTIES FIXTURES_SETUP optimized_single_kite)
# optimize.induced_speed_max: the single kite's hybrid optimum under a bound
# of 0.2 m/s on each induced-velocity component (its own largest is 0.37
# m/s): every component within it and the bound reached (we get 0.198 m/s at
# the nodes; the force falls to 212.2 kN from 216.1).
add_test(NAME cli.optimize_induced_speed_max_bounds_the_wake
  COMMAND sh -c "\"$1\" optimize \"$2\" --out \"$3\" && python3 \"$4\" \"$3/trajectory.csv\" \"$3/summary.json\" 0.2" _
    ${_kw} ${_cfg}/optimize_single_kite_induced_speed_max.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_induced_speed_max
    ${_it}/check_induced_speed_bound.py)
# A pumping cycle without gravity, tether mass and drag
# (integration/pumping_loyd.yaml) against the physics, from its
# trajectory.csv (integration/check_pumping_loyd.py): the winch's average
# power equals the wing's aerodynamic power over the cycle (an energy
# identity; we get 8e-6, bound 1e-4), stays below Loyd's limit for a free
# kite (we get 0.700 of it) and within 75-100 % of the limit corrected by the
# orbit's own cosine losses (we get 81.4 %).
add_test(NAME cli.optimize_pumping_cycle_within_loyds_limit
  COMMAND sh -c "\"$1\" optimize \"$2\" --out \"$3\" > /dev/null && python3 \"$4\" \"$3\"" _
    ${_kw} ${CMAKE_CURRENT_SOURCE_DIR}/integration/pumping_loyd.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_pumping_loyd
    ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_pumping_loyd.py)
# The Ampyx AP2 pumping cycle without induction (models/single_kite_pumping.yaml):
# its limits hold at every node and are active in their phases (we get the
# force limit on 0.76 of the reel-out, C_L max on 0.91; the force minimum on
# 0.46 and the fastest reel-in on 0.47 of the reel-in; bound 0.4), and the
# open-loop replay that `optimize` writes follows the cycle at the interval
# ends over its first fifth (we get 7e-4 m; bound 5e-3 m; at a quarter, where
# the reel-in starts and the open loop departs, 0.56 m).
add_test(NAME cli.optimize_pumping_cycle_holds_its_limits
  COMMAND sh -c "sed 's/  induction: true/  induction: false/' \"$2\" > \"$3.yaml\" && \"$1\" optimize \"$3.yaml\" --out \"$3\" > /dev/null && python3 \"$4\" \"$3\"" _
    ${_kw} ${PROJECT_SOURCE_DIR}/models/single_kite_pumping.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_pumping_ni
    ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_pumping_cycle.py)
set_tests_properties(cli.optimize_pumping_cycle_holds_its_limits PROPERTIES FIXTURES_SETUP optimized_pumping_ni)
add_test(NAME cli.replay_follows_the_optimal_pumping_cycle
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_replay_follows_cycle.py ${_kw}
    ${CMAKE_CURRENT_BINARY_DIR}/optimize_pumping_ni ${CMAKE_CURRENT_BINARY_DIR}/replay_pumping_ni 60 0.2 0.005)
set_tests_properties(cli.replay_follows_the_optimal_pumping_cycle PROPERTIES FIXTURES_REQUIRED optimized_pumping_ni)
# An induction step that does not converge within its iteration cap is
# retried in halves and reaches the fixed-step run's optimum (we get 1e-14).
add_test(NAME cli.optimize_halves_an_induction_step
  COMMAND sh -c "\"$1\" optimize \"$2\" --out \"$3\" && python3 \"$4\" \"$3/summary.json\" \"$5/wake/summary.json\"" _
    ${_kw} ${_cfg}/optimize_induction_halving.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_halving
    ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_halving.py ${CMAKE_CURRENT_BINARY_DIR}/optimize_single_kite)
set_tests_properties(cli.optimize_halves_an_induction_step PROPERTIES FIXTURES_REQUIRED optimized_single_kite)

# The steady wake (paper T's Gaunaa far wake at the loop's operating point)
# costs force against the same kite without induction, and the optimizer
# widens the loop against it (T from the 4 s bound of NI to about 4.5 s:
# paper T's trade of radius against induction); we get -7.99 % and 4.52 s.
add_test(NAME cli.optimize_single_kite_steady_wake_costs_force_and_widens_the_loop
  COMMAND sh -c "\"$1\" optimize \"$2\" --out \"$3/steady\" && python3 -c \"import json,sys; w=json.load(open(sys.argv[1])); n=json.load(open(sys.argv[2])); r=(w['avg_tether_force_N']-n['avg_tether_force_N'])/n['avg_tether_force_N']; print(r, w['period_s'], n['period_s']); sys.exit(0 if -0.10 < r < -0.05 and w['period_s'] > n['period_s'] + 0.2 else 1)\" \"$3/steady/summary.json\" \"$3/ni/summary.json\"" _
    ${_kw} ${PROJECT_SOURCE_DIR}/models/single_kite_trevisi.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_single_kite)
set_tests_properties(cli.optimize_single_kite_steady_wake_costs_force_and_widens_the_loop PROPERTIES FIXTURES_REQUIRED optimized_single_kite)
# paper B Fig. 11 for the single kite with the other wake kinds as points of
# the trade-off (a paired sweep: another wake model with its own settings):
# every case solves, the hybrid's discretization cases stay within 3 % of
# the reference while the steady wake is the farthest (we get E 9.9 %, the
# finest hybrid N_d 8 0.6 %, no induction 3.5 %), and tradeoff.png is drawn.
add_test(NAME cli.sweep_single_kite_tradeoff_with_the_steady_wake
  COMMAND sh -c "rm -rf \"$3\" && \"$1\" sweep \"$2\" --out \"$3\" > /dev/null && test -s \"$3/tradeoff.png\" && python3 -c \"import json,sys; r={c['label']: c for c in json.load(open(sys.argv[1]))}; [print(k, c['status'], c['E']) for k, c in r.items()]; e={k: c['E'] for k, c in r.items()}; ok=all(c['status']=='solved' for c in r.values()) and all(e[k] < 0.03 for k in ['N_d 0', 'N_d 1', 'N_d 8', 'M 8', 'N_f 1']) and e['steady (Gaunaa)'] > max(v for k, v in e.items() if k != 'steady (Gaunaa)'); sys.exit(0 if ok else 1)\" \"$3/results.json\"" _
    ${_kw} ${PROJECT_SOURCE_DIR}/models/sensitivity_single_kite.yaml ${CMAKE_CURRENT_BINARY_DIR}/sweep_single_kite)
add_test(NAME cli.optimize_steady_wake_without_a_root_keeps_the_last_step
  COMMAND sh -c "rm -rf \"$3\"; \"$1\" optimize \"$2\" --out \"$3\" > \"$3.log\" 2>&1; rc=$?; tail -1 \"$3.log\"; test $rc -eq 1 && grep -q 'closure has no root' \"$3.log\" && grep -q '\"status\": \"failed\"' \"$3/summary.json\"" _
    ${_kw} ${_cfg}/optimize_trevisi_no_root.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_trevisi_no_root)
# Post-optimal sensitivities (optimize.sensitivities) of the single kite
# without induction against re-solved optima at p +- h (warm started):
# the central differences converge to them with h^2; at the middle steps we
# get 1.7e-6 (wind speed), 7.4e-5 (wing mass), 1.4e-6 (tether density),
# 7.0e-6 (C_D0), and
# the envelope theorem holds to 3.4e-7 (the solver's tolerance).
add_test(NAME cli.optimize_sensitivities_agree_with_re_solved_optima
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_sensitivities.py ${_kw}
          ${_cfg}/optimize_sensitivities_single_kite.yaml ${CMAKE_CURRENT_BINARY_DIR}/sensitivities 1e-3
          dynamics.wind_speed=0.2,0.05,0.0125 dynamics.wing_mass=1,0.25,0.0625 dynamics.tether_density=20,5,1.25
          dynamics.cd0=0.002,0.0005,0.000125)
# The same for paper B's case A (the hybrid wake NLP): we get 3.1e-7 (wind
# speed, h = 0.025 m/s) and 1.9e-5 (wing mass, h = 10 kg) at the middle steps.
add_test(NAME cli.optimize_sensitivities_of_case_a_agree_with_re_solved_optima
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_sensitivities.py ${_kw}
          ${_cfg}/optimize_sensitivities_case_a.yaml ${CMAKE_CURRENT_BINARY_DIR}/sensitivities_case_a 1e-3
          dynamics.wind_speed=0.1,0.025 dynamics.wing_mass=40,10 wake.core_radius=0.4,0.1)
# What the optimum determines (optimize.flat_directions): the second-order
# change of case A's force with T held off its optimum against re-solves
# with T held (warm started): we measured deviations of 6.9 %, 4.6 % and
# 2.2 % at -1.5 %, -1 % and +0.5 % (falling with the step: the cubic term),
# steps inside the range over which the active set holds (-1.9 % to +0.6 %: its lower end is a bound multiplier
# near zero, which moves with the solver's path: -2.1 % by another
# homotopy to the same optimum).
add_test(NAME cli.optimize_flat_directions_of_case_a_agree_with_re_solved_optima
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_flat_directions.py ${_kw}
          ${_cfg}/optimize_flat_directions_case_a.yaml ${CMAKE_CURRENT_BINARY_DIR}/flat_directions_case_a 0.15
          -0.015 -0.01 0.005)
# optimize.hold: T and l_s held off the small NI optimum come back exactly,
# with a force no higher than the free optimum's (a restriction of it).
add_test(NAME cli.optimize_hold_fixes_the_held_quantities
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_hold.py ${_kw}
          ${_cfg}/optimize_small_ipopt.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_hold T=2.8 l_s=340)
cli_test(check_refuses_a_held_quantity_the_model_does_not_have 2 "optimize_bad_hold.yaml:5:9: optimize.hold: 'l_x' is not a design parameter of the model .its design parameters: l_t, l_s, d_t, d_s. T holds the period."
  ${_kw} check ${_cfg}/optimize_bad_hold.yaml)
cli_test(optimize_sensitivity_to_an_unknown_setting 2 "optimize.sensitivities: 'dynamics.wind_sped' is not a setting the components carry as a parameter .they carry: dynamics.wind_speed, dynamics.wing_mass, dynamics.tether_density, dynamics.cd0."
  ${_kw} check ${_cfg}/optimize_sensitivity_unknown.yaml)
# A wake's setting needs the wake in the NLP (the file has induction off).
cli_test(optimize_sensitivity_to_a_wake_setting_without_induction 2 "'wake.core_radius' is not a setting the components carry as a parameter .they carry: dynamics.wind_speed, dynamics.wing_mass, dynamics.tether_density, dynamics.cd0. a wake's settings need optimize.induction: true."
  ${_kw} check ${_cfg}/optimize_sensitivity_wake_without_induction.yaml)
# The tangent predictor (warm_start: tangent) reaches the same optima as the
# plain neighbour warm start, and says it was used (results.json `predictor`).
add_test(NAME cli.sweep_tangent_predictor_reaches_the_same_optima
  COMMAND sh -c "rm -rf \"$3\" && mkdir -p \"$3\" && sed -e 's/warm_start: tangent/warm_start: neighbour/' -e \"s|^base: |base: $4/|\" \"$2\" > \"$3/sweep_neighbour.yaml\" && \"$1\" sweep \"$2\" --out \"$3/tangent\" > /dev/null && \"$1\" sweep \"$3/sweep_neighbour.yaml\" --out \"$3/neighbour\" > /dev/null && grep -q 'tangent of case 0 along dynamics.wind_speed' \"$3/tangent/results.json\" && python3 ${_it}/compare_sweeps.py \"$3/tangent/results.csv\" \"$3/neighbour/results.csv\"" _
    ${_kw} ${_cfg}/sweep_tangent.yaml ${CMAKE_CURRENT_BINARY_DIR}/sweep_tangent ${_cfg})
# A steady wake where a command needs elements, and a convection law beside
# a steady wake: check names the key, its line and what the command needs.
cli_test(check_steady_wake_in_field_map 2 "simulate_steady_field_map.yaml:2:7: wake: 'gaunaa' is a steady wake model .*simulate mode field_map needs an element wake"
  ${_kw} check ${_cfg}/simulate_steady_field_map.yaml)
cli_test(check_convection_beside_a_steady_wake 2 "optimize_steady_with_convection.yaml:3:13: convection: not used with the steady wake model 'gaunaa'"
  ${_kw} check ${_cfg}/optimize_steady_with_convection.yaml)

# The same optimization on one thread and on three (more than the cores of a
# 2-core machine, a different partition of the blocks) gives bit for bit what
# the fixture got: block derivatives are summed per entry in block order and
# the BLAS under MUMPS is held to one thread (ipopt.blas_threads).
add_test(NAME cli.optimize_result_does_not_depend_on_the_thread_count
  COMMAND sh -c "OMP_NUM_THREADS=1 \"$1\" optimize \"$2\" --out \"$3/one_thread\" > /dev/null && OMP_NUM_THREADS=3 \"$1\" optimize \"$2\" --out \"$3/three_threads\" > /dev/null && python3 -c \"import json,sys; r=[json.load(open(f)) for f in sys.argv[1:]]; [print(s['threads'], repr(s['avg_tether_force_N']), s['iterations']) for s in r]; sys.exit(0 if [s['threads'] for s in r] == [1, 3] and len({(s['avg_tether_force_N'], s['iterations']) for s in r}) == 1 else 1)\" \"$3/one_thread/summary.json\" \"$3/three_threads/summary.json\"" _
    ${_kw} ${PROJECT_SOURCE_DIR}/models/single_kite_hybrid.yaml ${CMAKE_CURRENT_BINARY_DIR}/optimize_single_kite)

# ---- open-loop replay of an optimum (replay.yaml, controls.csv) ----
# An independent integration of the DAE (Radau IIA, rtol 1e-8) under the
# optimal controls follows the collocation solution over a whole loop: the
# dual kite with role reversal (the second half's controls swapped; we get
# 0.41 mm) and the single kite with plain periodicity (we get 3.9 cm).
add_test(NAME cli.replay_ni_dual_kite_follows_the_optimal_loop
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_replay.py ${_kw} ${CMAKE_CURRENT_BINARY_DIR}/optimize_ni follow 0.001)
set_tests_properties(cli.replay_ni_dual_kite_follows_the_optimal_loop PROPERTIES FIXTURES_REQUIRED optimized_ni)
add_test(NAME cli.replay_ni_single_kite_follows_the_optimal_loop
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_replay.py ${_kw} ${CMAKE_CURRENT_BINARY_DIR}/optimize_single_kite/ni follow 0.1)
set_tests_properties(cli.replay_ni_single_kite_follows_the_optimal_loop PROPERTIES FIXTURES_REQUIRED optimized_single_kite)
# Issue 5: the DAE with the wake marched from a vortex-free start, five loops
# under the wake-aware optimum's controls; over the last loop the marched
# induced velocity against the periodic wake (mode periodic_orbit) of the
# loop flown. Open loop the orbit drifts (it misses closing by 1.7 m), which
# limits the agreement: we get 8 %. The kite at rest (a steady orbit) gives
# second-order convergence to 6e-5 instead (TimeMarching test).
add_test(NAME cli.replay_single_kite_marched_wake_near_the_periodic_wake
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/integration/check_replay.py ${_kw} ${CMAKE_CURRENT_BINARY_DIR}/optimize_single_kite/wake periodic_wake 0.12)
set_tests_properties(cli.replay_single_kite_marched_wake_near_the_periodic_wake PROPERTIES FIXTURES_REQUIRED optimized_single_kite)

# ---- every shipped scenario and sweep file is valid ----
# `kitewake check` on each file under models/ (a sweep file: every case it
# would run, loaded and its components constructed).
file(GLOB_RECURSE _shipped RELATIVE ${PROJECT_SOURCE_DIR}/models CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/*.yaml)
foreach(f ${_shipped})
  string(REGEX REPLACE "\\.yaml$" "" _name ${f})
  string(REPLACE "/" "." _name ${_name})
  cli_test(check_shipped.${_name} 0 ": ok" ${_kw} check ${PROJECT_SOURCE_DIR}/models/${f})
endforeach()

# ---- one BLAS kernel set for every machine ----
# OpenBLAS picks its kernels for the CPU at run time; the AVX-512 kernels sum
# in another order than the AVX2 ones, and on the non-convex OCPs that round-off
# can lead the solver along another path to a nearby optimum (paper B's NI
# case: 8824.4 kN in 347 iterations with the AVX-512 kernels, 8827.4 kN in 217
# with the AVX2 ones; docs/validation.md). The end-to-end tests pin the AVX2
# (Haswell) kernels wherever the CPU has AVX2, so the figures they assert are
# the same on every such machine.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND EXISTS /proc/cpuinfo)
  file(READ /proc/cpuinfo _cpuinfo)
  if(_cpuinfo MATCHES " avx2 ")
    get_property(_cli_tests DIRECTORY PROPERTY TESTS)
    set_property(TEST ${_cli_tests} APPEND PROPERTY ENVIRONMENT OPENBLAS_CORETYPE=Haswell)
  endif()
endif()

# ---- import kitewake (the Python module) ----
if(KITEWAKE_PYTHON)
  add_test(NAME python.module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.module PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED optimized_ni
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;KITEWAKE_SOURCE=${PROJECT_SOURCE_DIR};KITEWAKE_CLI_NI=${CMAKE_CURRENT_BINARY_DIR}/optimize_ni/summary.json;KITEWAKE_BIN=$<TARGET_FILE:kitewake>")
endif()
