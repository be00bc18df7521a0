# The command line: main.cpp (thin), cli.cpp (parse + exit codes), one file per command.
add_executable(fracaleido main.cpp cli.cpp commands/common.cpp commands/still.cpp commands/validate.cpp
                          commands/devices.cpp commands/colors.cpp commands/encode.cpp commands/render.cpp
                          commands/eval.cpp commands/sweep.cpp commands/export.cpp commands/preview.cpp commands/audio.cpp)
target_include_directories(fracaleido PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fracaleido PRIVATE fracaleido_job fracaleido_preview fracaleido_core CLI11::CLI11 fracaleido_warnings)
if(FRACALEIDO_JEMALLOC)
  target_sources(fracaleido PRIVATE allocator.cpp)
  target_link_libraries(fracaleido PRIVATE PkgConfig::JEMALLOC)
endif()
install(TARGETS fracaleido RUNTIME DESTINATION bin)
