# The Slurm farm on a real single-node cluster (tools/farm/slurm-local): label "slurm".
# RUN_SERIAL: the array tasks use both cores; timing-based kills need a quiet machine.
add_test(NAME farm.SlurmRenderKillsAndRetries
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_render_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:fracaleido>)
set_tests_properties(farm.SlurmRenderKillsAndRetries PROPERTIES LABELS slurm RUN_SERIAL TRUE TIMEOUT 300)
