set(TELENANO_SAMPLES_DIR "${PROJECT_SOURCE_DIR}/../shared/afm-samples" CACHE PATH
    "Folder of real AFM scans used by the reader tests")

add_library(telenano_test_support STATIC support/samples.cpp support/run_cli.cpp support/no_system_calls.cpp)
target_include_directories(telenano_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(telenano_test_support PRIVATE
  TELENANO_SAMPLES_DEFAULT="${TELENANO_SAMPLES_DIR}")
target_link_libraries(telenano_test_support PUBLIC GTest::gtest telenano::core
                      PRIVATE telenano_options)

telenano_add_test_suite(NAME core DEPS telenano::core)
foreach(_m physics surface deformation objects imaging master control slave runtime viewer experiment gui)
  if(TARGET telenano_${_m})
    telenano_add_test_suite(NAME ${_m} DEPS telenano::${_m})
  endif()
endforeach()

# The viewer's and the GUI's tests reach their module's private headers and
# drive Dear ImGui themselves (a headless frame, a panel's widget).
if(TARGET telenano_viewer_tests OR TARGET telenano_gui_tests)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
endif()
foreach(_m viewer gui)
  if(TARGET telenano_${_m}_tests)
    target_include_directories(telenano_${_m}_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/${_m})
    target_link_libraries(telenano_${_m}_tests PRIVATE PkgConfig::IMGUI)
  endif()
endforeach()
if(TARGET telenano_net)
  telenano_add_test_suite(NAME net DEPS telenano::net SERIAL)
endif()

# The network-namespace tests delay and drop packets in user space where the
# kernel has no netem (libnetfilter-queue-dev, installed with the tests).
if(TARGET telenano_net_tests)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(NFQUEUE IMPORTED_TARGET libnetfilter_queue)
  if(NFQUEUE_FOUND)
    target_sources(telenano_net_tests PRIVATE net/link_delay.cpp)
    target_link_libraries(telenano_net_tests PRIVATE PkgConfig::NFQUEUE)
    target_compile_definitions(telenano_net_tests PRIVATE TELENANO_HAVE_NFQUEUE=1)
  endif()
endif()

# Gwyddion's own blind tip estimation beside ours (libgwyddion20-dev and
# libglib2.0-dev, installed with the tests); the comparison fails in CI
# without it and is skipped elsewhere.
if(TARGET telenano_imaging_tests)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GWY_GLIB IMPORTED_TARGET glib-2.0 gobject-2.0)
  find_path(GWY_INCLUDE_DIR libprocess/tip.h PATH_SUFFIXES gwyddion)
  find_path(GWY_CONFIG_DIR gwyconfig.h PATH_SUFFIXES gwyddion)
  find_library(GWY_PROCESS_LIB gwyprocess2)
  find_library(GWY_BASE_LIB gwyddion2)
  if(GWY_GLIB_FOUND AND GWY_INCLUDE_DIR AND GWY_CONFIG_DIR AND GWY_PROCESS_LIB AND GWY_BASE_LIB)
    add_library(telenano_gwyddion_tip STATIC support/gwyddion_tip.cpp)
    target_include_directories(telenano_gwyddion_tip PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
    target_include_directories(telenano_gwyddion_tip SYSTEM PRIVATE ${GWY_INCLUDE_DIR} ${GWY_CONFIG_DIR})
    target_link_libraries(telenano_gwyddion_tip PUBLIC telenano::surface
                          PRIVATE ${GWY_PROCESS_LIB} ${GWY_BASE_LIB} PkgConfig::GWY_GLIB telenano_options)
    target_link_libraries(telenano_imaging_tests PRIVATE telenano_gwyddion_tip)
    target_compile_definitions(telenano_imaging_tests PRIVATE TELENANO_HAVE_GWYDDION_TIP=1)
  else()
    message(STATUS "Gwyddion's library headers not found: the blind tip is not compared with Gwyddion's")
  endif()
endif()

if(TARGET telenano_experiment_tests)
  target_compile_definitions(telenano_experiment_tests PRIVATE TELENANO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(telenano_experiment_tests PRIVATE nlohmann_json::nlohmann_json)
endif()

# The command-line interface, tested through the real executable.
file(GLOB _cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*_test.cpp)
# The stations' command line runs separately and alone (see SERIAL above).
list(REMOVE_ITEM _cli_tests ${CMAKE_CURRENT_SOURCE_DIR}/app/net_cli_test.cpp)
# `master --gui` in process: the GUI over a master station and a slave
# station on DDS, with the command's MasterGuiSession compiled in.
list(REMOVE_ITEM _cli_tests ${CMAKE_CURRENT_SOURCE_DIR}/app/master_gui_rescan_test.cpp)
if(TARGET telenano_net AND TARGET telenano_gui_tests)
  add_executable(telenano_master_gui_tests app/master_gui_rescan_test.cpp
                 ${PROJECT_SOURCE_DIR}/src/app/master_gui_session.cpp
                 ${PROJECT_SOURCE_DIR}/src/app/master_gui_rescans.cpp)
  target_include_directories(telenano_master_gui_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/app)
  target_link_libraries(telenano_master_gui_tests PRIVATE telenano::gui telenano::net telenano_test_support
                        GTest::gtest_main telenano_options PkgConfig::IMGUI fmt::fmt)
  gtest_discover_tests(telenano_master_gui_tests DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "TELENANO_SAMPLES=${TELENANO_SAMPLES_DIR}" TIMEOUT 300 RUN_SERIAL TRUE)
endif()
if(TARGET telenano_net AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/net_cli_test.cpp)
  add_executable(telenano_net_cli_tests app/net_cli_test.cpp)
  target_link_libraries(telenano_net_cli_tests PRIVATE telenano_test_support GTest::gtest_main
                        nlohmann_json::nlohmann_json telenano::core telenano_options)
  target_compile_definitions(telenano_net_cli_tests PRIVATE TELENANO_EXE="$<TARGET_FILE:telenano>")
  add_dependencies(telenano_net_cli_tests telenano)
  gtest_discover_tests(telenano_net_cli_tests DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "TELENANO_SAMPLES=${TELENANO_SAMPLES_DIR}" TIMEOUT 300 RUN_SERIAL TRUE)
endif()
if(_cli_tests)
  add_executable(telenano_app_tests ${_cli_tests} $<TARGET_OBJECTS:telenano_alloc_hook>)
  target_link_libraries(telenano_app_tests PRIVATE telenano_test_support GTest::gtest_main
                        nlohmann_json::nlohmann_json telenano::core telenano_options)
  target_compile_definitions(telenano_app_tests PRIVATE TELENANO_EXE="$<TARGET_FILE:telenano>")
  add_dependencies(telenano_app_tests telenano)
  target_precompile_headers(telenano_app_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>)
  gtest_discover_tests(telenano_app_tests DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "TELENANO_SAMPLES=${TELENANO_SAMPLES_DIR}" TIMEOUT 300)
endif()
