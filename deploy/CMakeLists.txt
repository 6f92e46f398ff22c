add_subdirectory(monitoring)
add_subdirectory(cli)
add_subdirectory(python)

if(REMPS_BUILD_TESTS)
  add_test(NAME TransportBoundary.TheTreeKeepsFastDdsInsideItsAdapter
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_transport_boundary.sh ${PROJECT_SOURCE_DIR})
  add_test(NAME TransportBoundary.EachKindOfLeakIsCaught
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_transport_boundary_test.sh)
  # No script under pipefail pipes into grep -q or head (a pipeline that fails by timing).
  add_test(NAME Pipefail.NoScriptPipesIntoAnEarlyExitingReader
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_pipefail.sh ${PROJECT_SOURCE_DIR})
  add_test(NAME Pipefail.EachEarlyExitingReaderIsCaught
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_pipefail_test.sh)

  # The .deb, extracted into a temporary root, runs on its own.
  add_test(NAME Package.TheDebRunsFromAnExtractedRoot
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(Package.TheDebRunsFromAnExtractedRoot PROPERTIES RUN_SERIAL TRUE)

  # The Slurm launch on a real one-node cluster (slurm-wlm, munge), secured.
  add_test(NAME Slurm.ASecuredJobReproducesTheInProcessRun
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(Slurm.ASecuredJobReproducesTheInProcessRun PROPERTIES
    RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

  # The shipped Prometheus files (deploy/prometheus): configs and rules parse, the
  # alerts fire when, and only when, they should.
  find_program(PROMTOOL promtool REQUIRED)
  set(prometheus_dir ${CMAKE_CURRENT_SOURCE_DIR}/prometheus)
  foreach(config remps remps-slurm)
    add_test(NAME Prometheus.ScrapeConfig_${config}_IsValid
      COMMAND ${PROMTOOL} check config ${prometheus_dir}/${config}.yml)
  endforeach()
  add_test(NAME Prometheus.RulesAreValid
    COMMAND ${PROMTOOL} check rules ${prometheus_dir}/rules.yml ${prometheus_dir}/alerts.yml)
  add_test(NAME Prometheus.AlertsFireAsTheirUnitTestsSay
    COMMAND ${PROMTOOL} test rules ${prometheus_dir}/alerts_test.yml)
endif()
