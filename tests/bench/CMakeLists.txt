# The benchmark harness (tools/bench): its counters against the code and the CPU reference.
fracaleido_test(bench_flops_tests SOURCES bench_flops_test.cpp LIBS fracaleido_bench)
fracaleido_test(bench_gpu_tests SOURCES bench_de_count_test.cpp bench_de_ceiling_test.cpp LIBS fracaleido_bench LABEL gpu)
target_include_directories(bench_gpu_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/gpu)

# The scripts: the .fract generator against the matched pair, and a tiny run of
# tools/bench/run whose JSON must carry every figure (label bench: it runs Mandelbulber2).
add_test(NAME bench.FractFromTimeline
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/fract_from_timeline_test.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:fracaleido>)
# Each case runs `fracaleido eval` (~1 s; much more on a loaded machine): a generous timeout.
set_tests_properties(bench.FractFromTimeline PROPERTIES LABELS unit TIMEOUT 300)
add_test(NAME bench.QuickRunJson
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke_test.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:fracaleido> $<TARGET_FILE:fracaleido-bench>)
set_tests_properties(bench.QuickRunJson PROPERTIES LABELS bench RUN_SERIAL TRUE TIMEOUT 300)
# The classic fractals against Mandelbulber2's own formulas (label mandelbulber2: it runs it).
add_test(NAME mandelbulber2.ClassicShapes
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/mandelbulber_shapes_test.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:fracaleido>)
set_tests_properties(mandelbulber2.ClassicShapes PROPERTIES LABELS mandelbulber2 TIMEOUT 600)
