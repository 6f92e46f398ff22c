# Wire and file schemas, generated at build time (never committed).

# --- Protobuf: experiment config, checkpoint, run summary, recordings, fitted models.
set(REMPS_PROTOS experiment.proto checkpoint.proto record.proto model.proto)
set(proto_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(proto_srcs)
foreach(proto ${REMPS_PROTOS})
  get_filename_component(stem ${proto} NAME_WE)
  list(APPEND proto_srcs ${proto_gen_dir}/${stem}.pb.cc ${proto_gen_dir}/${stem}.pb.h)
endforeach()
add_custom_command(
  OUTPUT ${proto_srcs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${proto_gen_dir}/idl
  COMMAND protobuf::protoc --cpp_out=${proto_gen_dir} -I ${CMAKE_CURRENT_SOURCE_DIR}
          ${REMPS_PROTOS}
  DEPENDS ${REMPS_PROTOS}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "protoc: ${REMPS_PROTOS}")
add_library(remps_idl_proto STATIC ${proto_srcs})
target_include_directories(remps_idl_proto PUBLIC ${proto_gen_dir})
target_link_libraries(remps_idl_proto PUBLIC protobuf::libprotobuf)
add_library(remps::idl::proto ALIAS remps_idl_proto)

# --- DDS topic types (fastddsgen 2.3.0 for Fast DDS 2.9).
set(dds_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/dds_gen)
set(dds_srcs ${dds_gen_dir}/remps_topics.cxx ${dds_gen_dir}/remps_topics.h
             ${dds_gen_dir}/remps_topicsPubSubTypes.cxx
             ${dds_gen_dir}/remps_topicsPubSubTypes.h)
add_custom_command(
  OUTPUT ${dds_srcs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${dds_gen_dir}
  COMMAND ${FASTDDSGEN} -replace -d ${dds_gen_dir}
          ${CMAKE_CURRENT_SOURCE_DIR}/remps_topics.idl > ${dds_gen_dir}/fastddsgen.log
  DEPENDS remps_topics.idl
  COMMENT "fastddsgen: remps_topics.idl")
add_library(remps_idl_dds STATIC ${dds_srcs})
target_include_directories(remps_idl_dds SYSTEM PUBLIC ${dds_gen_dir})
target_link_libraries(remps_idl_dds PUBLIC fastrtps fastcdr)
add_library(remps::idl::dds ALIAS remps_idl_dds)
