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

# DDS Security: Cyclone's three plugins are loaded by full path (Debian
# ships them beside libddsc, off the library path); the keystore is made and
# checked with OpenSSL's libcrypto (libssl-dev).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(LibXml2 REQUIRED)  # the documents' XML (libxml2-dev)
get_target_property(_ddsc_lib CycloneDDS::ddsc LOCATION)
get_filename_component(_ddsc_dir "${_ddsc_lib}" DIRECTORY)
find_path(TELENANO_DDS_SECURITY_DIR libdds_security_auth.so
          PATHS ${_ddsc_dir}/libddsc0debian ${_ddsc_dir} NO_DEFAULT_PATH)
if(NOT TELENANO_DDS_SECURITY_DIR)
  message(FATAL_ERROR "Cyclone DDS's security plugins (libdds_security_auth.so) not found beside ${_ddsc_lib}")
endif()

telenano_add_module(NAME net DEPS telenano::core telenano::runtime telenano::slave telenano::control telenano::objects
                    telenano::master CycloneDDS::ddsc
                    PRIVATE_DEPS telenano_net_msgs fmt::fmt OpenSSL::Crypto LibXml2::LibXml2)
target_compile_definitions(telenano_net PRIVATE TELENANO_DDS_SECURITY_DIR="${TELENANO_DDS_SECURITY_DIR}")
