# tests/cli: the quadsim binary end to end (bash scripts beside this file).
#   - every shipped scenario (assets/scenarios/**.yaml) passes: exit 0, status ok;
#   - the expected failures in tests/data/cli fail as they should (exit 1 and 3);
#   - every file of the bad-input corpus tests/data/bad gives its message and exit 2;
#   - `quadsim check` passes the swarm scenarios; check -j 1 and -j 2 agree byte for byte; reruns are bit-identical; SIGINT leaves a
#     complete CSV; --help, usage errors, unwritable outputs and overrides;
#   - errors from command-line options are reported like the file's own.
set(CLI_TESTS ${CMAKE_CURRENT_SOURCE_DIR})
set(CLI_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(CLI_DATA ${QUADSIM_TEST_DATA})
set(SCENARIOS ${PROJECT_SOURCE_DIR}/assets/scenarios)

function(cli_test name)
  add_test(NAME cli.${name} COMMAND bash ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300)
endfunction()

# The SITL scenarios need a firmware on the other end: cli.sitl flies them against the stand-in.
file(GLOB_RECURSE SHIPPED_SCENARIOS CONFIGURE_DEPENDS ${SCENARIOS}/*.yaml)
list(FILTER SHIPPED_SCENARIOS EXCLUDE REGEX "/scenarios/sitl/")
file(GLOB SCENARIO_FOLDERS LIST_DIRECTORIES true ${SCENARIOS}/*)
list(FILTER SCENARIO_FOLDERS EXCLUDE REGEX "/scenarios/sitl$")
foreach(file ${SHIPPED_SCENARIOS})
  file(RELATIVE_PATH rel ${SCENARIOS} ${file})
  string(REGEX REPLACE "\\.yaml$" "" rel ${rel})
  string(REPLACE "/" "." id ${rel})
  cli_test(scenario.${id} ${CLI_TESTS}/run_expect.sh $<TARGET_FILE:quadsim> 0 ok ${CLI_WORK}/scenario/${id} ${file})
endforeach()

cli_test(expected_failure.arch_too_high ${CLI_TESTS}/run_expect.sh $<TARGET_FILE:quadsim> 1 failed_expectations
         ${CLI_WORK}/arch_too_high ${CLI_DATA}/cli/arch_too_high.yaml)
cli_test(expected_failure.diverge ${CLI_TESTS}/run_expect.sh $<TARGET_FILE:quadsim> 3 diverged
         ${CLI_WORK}/diverge ${CLI_DATA}/cli/diverge.yaml)

file(GLOB BAD_INPUTS CONFIGURE_DEPENDS ${CLI_DATA}/bad/*.yaml)
foreach(file ${BAD_INPUTS} ${CLI_DATA}/bad/nonexistent.yaml)
  get_filename_component(case ${file} NAME)
  get_filename_component(id ${file} NAME_WE)
  cli_test(bad_input.${id} ${CLI_TESTS}/bad_input.sh $<TARGET_FILE:quadsim> ${CLI_DATA}/bad ${case})
endforeach()

# The docs' key tables are made from the fields (quadsim keys).
cli_test(keys ${CLI_TESTS}/keys.sh $<TARGET_FILE:quadsim> ${PROJECT_SOURCE_DIR}/docs ${CLI_WORK}/keys)

# Sweeps: -j, shards and merge give the same bytes; replay; bad specs get their message.
cli_test(sweep ${CLI_TESTS}/sweep.sh $<TARGET_FILE:quadsim> ${CLI_DATA} ${CLI_WORK}/sweep)
file(GLOB BAD_SWEEPS CONFIGURE_DEPENDS ${CLI_DATA}/bad_sweeps/*.yaml)
foreach(file ${BAD_SWEEPS})
  get_filename_component(case ${file} NAME)
  get_filename_component(id ${file} NAME_WE)
  cli_test(bad_sweep.${id} ${CLI_TESTS}/bad_input.sh $<TARGET_FILE:quadsim> ${CLI_DATA}/bad_sweeps ${case} sweep)
endforeach()

# quadsim-mpi (where Open MPI is installed): the bytes of -j 1 with three ranks, and check's
# table. Not under
# the sanitizers (.ci/run): Open MPI's own allocations are not ours.
find_program(MPIRUN mpirun)
if(TARGET quadsim-mpi AND MPIRUN)
  cli_test(mpi ${CLI_TESTS}/mpi.sh $<TARGET_FILE:quadsim> $<TARGET_FILE:quadsim-mpi> ${CLI_DATA}
           ${SCENARIOS}/collision ${CLI_WORK}/mpi)
  set_tests_properties(cli.mpi PROPERTIES LABELS mpi)
endif()

# The swarm scenarios as a suite, the way a CI job would run them.
add_test(NAME cli.check.swarm COMMAND quadsim check ${SCENARIOS}/swarm)
add_test(NAME cli.check.wind COMMAND quadsim check ${SCENARIOS}/wind)
cli_test(check_jobs ${CLI_TESTS}/check_jobs.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/check_jobs ${SCENARIO_FOLDERS}
         ${CLI_DATA}/cli/arch_too_high.yaml ${CLI_DATA}/cli/diverge.yaml)
# It flies every shipped scenario twice more, whose flights cli.scenario.* sanitize: not
# under the sanitizers (.ci/run).
set_tests_properties(cli.check_jobs PROPERTIES LABELS reflies)
cli_test(determinism ${CLI_TESTS}/determinism.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/determinism
         ${SCENARIOS}/hover_noisy.yaml)
cli_test(stop_signals ${CLI_TESTS}/stop_signals.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/stop_signals
         ${CLI_DATA}/cli/long_hover.yaml ${CLI_DATA}/sweeps/hover_small.yaml)
cli_test(check_suite ${CLI_TESTS}/check_suite.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/check_suite
         ${CLI_DATA}/bad/duplicate_key.yaml)
cli_test(output_space ${CLI_TESTS}/output_space.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/output_space
         ${SCENARIOS}/hover.yaml ${CLI_DATA}/sweeps/hover_small.yaml)
cli_test(interrupt ${CLI_TESTS}/interrupt.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/interrupt
         ${CLI_DATA}/cli/long_hover.yaml)
cli_test(usage ${CLI_TESTS}/usage.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/usage)
cli_test(paths ${CLI_TESTS}/paths.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/paths)

# The consumer examples, built against this build installed (with the build's warnings
# and sanitizers, so that they link against its libraries).
set(EXAMPLE_CXX_FLAGS "-Wall -Wextra -Wpedantic")
if(QUADSIM_WERROR)
  string(APPEND EXAMPLE_CXX_FLAGS " -Werror")
endif()
if(QUADSIM_SANITIZE)
  string(APPEND EXAMPLE_CXX_FLAGS " -fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
cli_test(examples ${CLI_TESTS}/examples.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}/examples ${CLI_WORK}/examples
         "${EXAMPLE_CXX_FLAGS}")
if(QUADSIM_BENCH)
  cli_test(bench_options ${CLI_TESTS}/bench_options.sh ${CMAKE_BINARY_DIR}/bench)
endif()
# The layers' include rules from the preprocessor's view of every file (layers.py), and
# each kind of violation planted in a tree of links must fail it (layers_planted.py).
if(QUADSIM_PYTHON_DIR)
  set(LAYERS_PYTHON ${QUADSIM_PYTHON})  # the module's interpreter
else()
  find_program(LAYERS_PYTHON python3 REQUIRED)
endif()
add_test(NAME cli.layers COMMAND ${LAYERS_PYTHON} ${CLI_TESTS}/layers.py ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME cli.layers_planted COMMAND ${LAYERS_PYTHON} ${CLI_TESTS}/layers_planted.py ${PROJECT_SOURCE_DIR}
         ${CMAKE_BINARY_DIR} ${CLI_WORK}/layers_planted)
set_tests_properties(cli.layers cli.layers_planted PROPERTIES TIMEOUT 300)
# The figures' style, checked against the data, samples.csv and summary.json's contacts,
# and the gallery (docs/gallery.md) regenerated.
add_test(NAME cli.plots COMMAND ${LAYERS_PYTHON} ${CLI_TESTS}/plots.py $<TARGET_FILE:quadsim> ${PROJECT_SOURCE_DIR}
         ${CLI_WORK}/plots)
set_tests_properties(cli.plots PROPERTIES TIMEOUT 300)
cli_test(option_errors ${CLI_TESTS}/option_errors.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/option_errors ${CLI_DATA}/cli)

# The paper's study and the flight video (ffprobe from Debian's ffmpeg decodes it).
cli_test(paper ${CLI_TESTS}/paper.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/paper)
cli_test(video ${CLI_TESTS}/video.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/video ${SCENARIOS}/hover.yaml
         ${CLI_DATA}/cli/chase_160x90.yaml 10)
cli_test(video_swarm ${CLI_TESTS}/video.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/video_swarm ${SCENARIOS}/swarm/head_on.yaml
         ${CLI_DATA}/cli/chase_160x90.yaml 5 --follow blue)
cli_test(video_interrupt ${CLI_TESTS}/video_interrupt.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/video_interrupt
         ${CLI_DATA}/cli/long_hover.yaml ${CLI_DATA}/cli/chase_160x90.yaml)
cli_test(compare ${CLI_TESTS}/compare.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/compare ${SCENARIOS}/paper/s2_x_pd.yaml)
cli_test(compare.wind ${CLI_TESTS}/compare.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/compare_wind ${SCENARIOS}/wind/gap_gust.yaml)
cli_test(compare_against ${CLI_TESTS}/compare_against.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/compare_against ${SCENARIOS}/paper/s2_x_pd.yaml)
# S2's first 8 s (the step and its settling) through Octave's ode45: about 100 s of Octave.
cli_test(octave_round_trip ${CLI_TESTS}/octave_round_trip.sh $<TARGET_FILE:quadsim> ${CLI_WORK}/octave_round_trip
         ${SCENARIOS}/paper/s2_x_pd.yaml ${PROJECT_SOURCE_DIR}/examples/octave/quadcopter_ne.m 8)
set_tests_properties(cli.octave_round_trip PROPERTIES LABELS octave COST 1000)  # first, beside the rest

# SITL: every scenario of assets/scenarios/sitl against the stand-in firmware, twice (the
# same bytes), and two vehicles on two stand-ins; a silent firmware and one gone in
# mid-flight (exit 4, controller_lost, the telemetry up to then); a port already taken
# (exit 2, one message).
cli_test(sitl ${CLI_TESTS}/sitl.sh $<TARGET_FILE:quadsim> $<TARGET_FILE:standin_betaflight>
         $<TARGET_FILE:standin_ardupilot> $<TARGET_FILE:standin_px4> ${CLI_WORK}/sitl
         ${SCENARIOS}/sitl ${CLI_DATA}/cli/sitl_two_vehicles.yaml)
