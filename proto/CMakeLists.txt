# The generated headers are included as "proto/<name>.pb.h" (FindProtobuf keeps the path
# relative to the source dir, so one include root serves them and the sources).
set(EVOSIG_PROTOS genome.proto evaluation.proto wire.proto experiment.proto usage.proto checkpoint.proto status.proto)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${gen_dir}/proto)
add_library(evosig_proto STATIC)
protobuf_generate(TARGET evosig_proto LANGUAGE cpp
  PROTOS ${EVOSIG_PROTOS}
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${gen_dir}/proto)
target_include_directories(evosig_proto PUBLIC ${gen_dir})
target_link_libraries(evosig_proto PUBLIC protobuf::libprotobuf)
