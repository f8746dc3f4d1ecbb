# Generates C++ messages and gRPC stubs from proto/sprung/v1/*.proto into the build tree.
file(GLOB SPRUNG_PROTOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sprung/v1/*.proto)
set(GEN_DIR ${CMAKE_BINARY_DIR})
set(GEN_SRCS)
get_target_property(GRPC_CPP_PLUGIN gRPC::grpc_cpp_plugin LOCATION)
foreach(proto ${SPRUNG_PROTOS})
  get_filename_component(base ${proto} NAME_WE)
  set(out ${GEN_DIR}/sprung/v1/${base})
  add_custom_command(
    OUTPUT ${out}.pb.cc ${out}.pb.h ${out}.grpc.pb.cc ${out}.grpc.pb.h
    COMMAND protobuf::protoc
      --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
      --cpp_out=${GEN_DIR} --grpc_out=${GEN_DIR}
      --plugin=protoc-gen-grpc=${GRPC_CPP_PLUGIN}
      ${proto}
    DEPENDS ${proto} protobuf::protoc
    COMMENT "protoc ${base}.proto")
  list(APPEND GEN_SRCS ${out}.pb.cc ${out}.grpc.pb.cc)
endforeach()
add_library(sprung_proto STATIC ${GEN_SRCS})
target_compile_options(sprung_proto PRIVATE -Wno-pedantic -Wno-error)
target_link_libraries(sprung_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_include_directories(sprung_proto PUBLIC ${GEN_DIR})
add_subdirectory(json)
