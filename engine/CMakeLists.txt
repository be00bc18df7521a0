# One small library per module; dependencies point one way (see docs/architecture.md).
foreach(module core fractal scene timeline shader gpu render output job)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
