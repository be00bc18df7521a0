# Every third-party package, found once, with the workarounds this stack needs (docs/architecture.md).
find_package(Threads REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glslang CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)          # target: yaml-cpp (0.7 has no namespace)
find_package(fmt CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED PATHS /usr/share/cmake)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)        # glTF files (engine/export)
find_package(meshoptimizer CONFIG REQUIRED)   # mesh simplification (engine/export)
# OpenVDB 10 ships only a find module, beside its package; it needs Boost's iostreams headers.
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)                 # level-set volumes (engine/export)
find_package(PkgConfig REQUIRED)
# OCIO's CMake config is installed where find_package does not look and computes a wrong prefix.
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
# Debian builds cpp-httplib as a library with TLS, zlib and brotli: its .pc carries the defines
# the header's classes depend on (`fracaleido preview`).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# FFmpeg's libraries (video output, audio decoding and resampling); one target for all five.
# FFTW (single precision) and aubio: audio drives (engine/audio).
pkg_check_modules(AV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale libswresample)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3f)
pkg_check_modules(AUBIO REQUIRED IMPORTED_TARGET aubio)
if(FRACALEIDO_JEMALLOC)
  pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)  # the executable's allocator (app/allocator.cpp)
endif()

# OpenImageIO 2.4.7 lists /usr/include/opencv4 as an include dir even without OpenCV; that
# non-existent path makes the generate step fail. Remove it.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_oiio_includes)
  list(FILTER _oiio_includes EXCLUDE REGEX "opencv4")
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")
endif()

if(FRACALEIDO_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
endif()
