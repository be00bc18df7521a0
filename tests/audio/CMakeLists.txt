# The audio analyses on tones made by the tests (test_tones.h).
fracaleido_test(audio_tests SOURCES analysis_test.cpp LIBS fracaleido_audio)
