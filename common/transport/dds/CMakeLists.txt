# The DDS adapter: the only library that links Fast DDS. Its contract is
# dds_bus.h, which names no Fast DDS type, so Fast DDS and the generated wire
# types stay private; the wire-level tests and benchmark here name them.
find_package(OpenSSL REQUIRED)  # the subject hash of actor certificates

remps_library(NAME remps_transport_dds
  SRCS conversions.cc dds_participant.cc dds_bus.cc transition_blocks.cc
       shared_memory_files.cc addressee_filter.cc actor_identities.cc
       key_material_watch.cc
  HDRS conversions.h dds_participant.h remps_bus.h dds_bus.h transition_blocks.h
       shared_memory_files.h addressee_filter.h actor_identities.h
       key_material_watch.h
  DEPS remps::transport
  PRIVATE_DEPS remps::idl::dds fastrtps fastcdr OpenSSL::Crypto)

# The shipped DDS profiles and the security script, by path, for the tests and
# benchmarks that create participants themselves (when the target is built).
function(remps_dds_paths target)
  if(TARGET ${target})
    target_compile_definitions(${target} PRIVATE
      REMPS_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml"
      REMPS_SECURITY_SCRIPT="${PROJECT_SOURCE_DIR}/deploy/security/remps-security.sh")
  endif()
endfunction()

remps_test(NAME transport_dds_test
  SRCS conversions_test.cc dds_loopback_test.cc transition_blocks_test.cc
       shared_memory_files_test.cc addressee_filter_test.cc
  DEPS remps::transport::dds remps::idl::dds)
remps_dds_paths(transport_dds_test)

# DDS Security with the material of deploy/security/remps-security.sh.
remps_test(NAME transport_security_test
  SRCS security_test.cc
  DEPS remps::transport::dds remps::idl::dds)
remps_dds_paths(transport_security_test)

# A rogue participant floods a real run with malformed batches (wire-level, so
# it lives with the adapter).
remps_process_test(NAME rogue_batch_test
  SRCS rogue_batch_test.cc
  DEPS remps::transport::dds remps::idl::dds)

# Forged participant unregistrations (CVE-2023-50257) against a running run.
remps_process_test(NAME forged_disconnect_test
  SRCS forged_disconnect_test.cc
  DEPS fastrtps)

# A secured run against a participant without certificates.
remps_process_test(NAME secure_run_test
  SRCS secure_run_test.cc
  DEPS remps::transport::dds remps::idl::dds)

remps_benchmark(NAME transport_benchmark
  SRCS transport_benchmark.cc
  DEPS remps::transport::dds remps::idl::dds remps::rollout remps::cmdp
       remps::policy)
remps_dds_paths(transport_benchmark)

# How long joining a running run takes, unsecured and secured.
remps_benchmark(NAME join_benchmark
  SRCS join_benchmark.cc
  DEPS remps::transport::dds remps::idl::dds)
remps_dds_paths(join_benchmark)
