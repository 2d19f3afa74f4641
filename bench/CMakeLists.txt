# Google Benchmark programs, one per module (bench/<module>_bench.cpp).
# The `telenano bench ...` subcommands print the figures the issues name;
# these programs give the finer per-function view.
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(_b ${_benches})
  get_filename_component(_name ${_b} NAME_WE)
  string(REGEX REPLACE "_bench$" "" _mod ${_name})
  if(TARGET telenano_${_mod})
    add_executable(telenano_${_name} ${_b} $<TARGET_OBJECTS:telenano_alloc_hook>)
    target_link_libraries(telenano_${_name} PRIVATE telenano::${_mod} benchmark::benchmark_main
                          telenano_options)
    # A module's benchmark may time its private parts (src/<module>/*.hpp).
    target_include_directories(telenano_${_name} PRIVATE ${PROJECT_SOURCE_DIR}/src/${_mod})
  endif()
endforeach()
