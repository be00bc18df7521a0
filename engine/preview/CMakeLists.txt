# `fracaleido preview`: the HTTP server (cpp-httplib, inside preview_server.cpp only), the page
# embedded from page/index.html, the document (file, overrides, reloads), the device's renderers
# for preview sizes, the file watch and the request guard.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/page/index.html FRACALEIDO_PAGE_HTML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/index.html)
configure_file(page_html.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/page_html.cpp @ONLY)

# The guard alone, for its tests and the fuzz target (no server, no device).
add_library(fracaleido_preview_guard STATIC request_guard.cpp)
target_link_libraries(fracaleido_preview_guard PUBLIC fracaleido_core PRIVATE fracaleido_warnings)

add_library(fracaleido_preview STATIC preview_server.cpp preview_document.cpp preview_renderer.cpp file_watch.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/page_html.cpp)
target_link_libraries(fracaleido_preview
  PUBLIC fracaleido_job fracaleido_preview_guard
  PRIVATE PkgConfig::HTTPLIB Threads::Threads fracaleido_warnings)
