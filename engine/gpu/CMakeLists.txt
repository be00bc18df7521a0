# Vulkan compute, with no knowledge of fractals. vulkan_raii.hpp is included by the two .cpp
# files that talk to Vulkan (through vulkan_objects.h) and by no public header.
add_library(fracaleido_gpu STATIC context.cpp resources.cpp device_selection.cpp prefault.cpp driver_filter.cpp)
target_link_libraries(fracaleido_gpu PUBLIC fracaleido_core PRIVATE Vulkan::Vulkan Threads::Threads fracaleido_warnings)
