add_subdirectory(monitoring)
add_subdirectory(cli)

if(REMPS_BUILD_TESTS)
  add_test(NAME TransportBoundary.TheTreeKeepsFastDdsInsideItsAdapter
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_transport_boundary.sh ${PROJECT_SOURCE_DIR})
  add_test(NAME TransportBoundary.EachKindOfLeakIsCaught
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_transport_boundary_test.sh)
endif()
