fracaleido_test(core_tests SOURCES errors_test.cpp suggest_test.cpp hash_test.cpp aovs_test.cpp LIBS fracaleido_core)
