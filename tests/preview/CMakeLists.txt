# The preview server: its door (no device), its API on lavapipe through an HTTP client, and a
# real browser driving the page (label browser: Chromium through Selenium).
fracaleido_test(preview_guard_tests SOURCES request_guard_test.cpp LIBS fracaleido_preview_guard)
fracaleido_test(preview_gpu_tests SOURCES preview_server_test.cpp LIBS fracaleido_preview PkgConfig::HTTPLIB LABEL gpu)
add_test(NAME browser.PreviewPage
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser_preview_test.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:fracaleido>)
set_tests_properties(browser.PreviewPage PROPERTIES LABELS browser TIMEOUT 600)
