# Master and slave stations in separate processes over DDS (Eclipse Cyclone
# DDS, C API). The wire types are generated from msg/*.idl by idlc at build
# time; docs/net.md describes the topics.
find_package(CycloneDDS REQUIRED)
enable_language(C)

# The generated C is compiled on its own, without telenano's C++ warning set.
idlc_generate(TARGET telenano_net_idl
              FILES ${CMAKE_CURRENT_SOURCE_DIR}/msg/ros_types.idl ${CMAKE_CURRENT_SOURCE_DIR}/msg/telenano_msgs.idl
              INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/msg
              DEFAULT_EXTENSIBILITY final)
add_library(telenano_net_msgs STATIC)
target_link_libraries(telenano_net_msgs PRIVATE telenano_net_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(telenano_net_msgs SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
set_target_properties(telenano_net_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)

telenano_add_module(NAME net DEPS telenano::core telenano::runtime telenano::slave telenano::control telenano::objects
                    telenano::master CycloneDDS::ddsc
                    PRIVATE_DEPS telenano_net_msgs fmt::fmt)
