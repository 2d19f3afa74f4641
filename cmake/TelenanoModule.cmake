# telenano_add_module(NAME <module> [DEPS <targets...>] [PRIVATE_DEPS <targets...>])
#
# One static library per module: sources are src/<module>/*.cpp, public
# headers are include/telenano/<module>/*.hpp. The target is telenano_<module>
# with the alias telenano::<module>.
function(telenano_add_module)
  cmake_parse_arguments(M "" "NAME" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  file(GLOB _hdr CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/telenano/${M_NAME}/*.hpp)
  add_library(telenano_${M_NAME} STATIC ${_src} ${_hdr})
  add_library(telenano::${M_NAME} ALIAS telenano_${M_NAME})
  target_include_directories(telenano_${M_NAME} PUBLIC ${PROJECT_SOURCE_DIR}/include
                                                 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(telenano_${M_NAME} PUBLIC ${M_DEPS} PRIVATE telenano_options ${M_PRIVATE_DEPS})
  set_target_properties(telenano_${M_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# telenano_add_test_suite(NAME <module> DEPS <targets...>)
#
# One GoogleTest executable per module from tests/<module>/*_test.cpp. The
# test files mirror src/<module>/ one to one.
function(telenano_add_test_suite)
  # SERIAL: the suite's tests run alone (real-time loops in separate
  # processes whose results depend on getting the CPU on time).
  cmake_parse_arguments(T "SERIAL" "NAME" "DEPS" ${ARGN})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${T_NAME}/*_test.cpp)
  if(NOT _src)
    return()
  endif()
  # The counting operator new is linked as an object file, not through an
  # archive: under ASan the sanitizer runtime would otherwise resolve
  # operator new first and the archive member would never be pulled in.
  add_executable(telenano_${T_NAME}_tests ${_src} $<TARGET_OBJECTS:telenano_alloc_hook>)
  target_link_libraries(telenano_${T_NAME}_tests PRIVATE ${T_DEPS} telenano_test_support
                        GTest::gtest_main telenano_options)
  # A suite tests its module's private headers too (src/<module>/*.hpp).
  target_include_directories(telenano_${T_NAME}_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/${T_NAME})
  # GoogleTest's headers are in every test file: compile them once per suite.
  target_precompile_headers(telenano_${T_NAME}_tests PRIVATE <gtest/gtest.h>)
  set(_serial)
  if(T_SERIAL)
    set(_serial RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(telenano_${T_NAME}_tests
    DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "TELENANO_SAMPLES=${TELENANO_SAMPLES_DIR}" TIMEOUT 300 ${_serial})
endfunction()
