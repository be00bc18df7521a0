# fracaleido-mm-probe (tools/bench/probes): a measurement of this machine's address-space costs
# (docs/performance.md, "Where a still's CPU goes"). Built with the project, never run by CI.
add_executable(fracaleido-mm-probe mm_contention.cpp)
target_link_libraries(fracaleido-mm-probe PRIVATE Threads::Threads fracaleido_warnings)
