add_library(fracaleido_job STATIC still_job.cpp)
target_link_libraries(fracaleido_job
  PUBLIC fracaleido_core fracaleido_timeline fracaleido_render fracaleido_output
  PRIVATE fracaleido_warnings)
