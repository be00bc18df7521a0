add_library(fracaleido_job STATIC still_job.cpp color_setup.cpp encode_job.cpp
  render_job.cpp render_session.cpp frame_plan.cpp frame_spec.cpp frame_sink.cpp writer_thread.cpp eval_job.cpp video_sink.cpp stop_signals.cpp
  later_threads_cpu.cpp frame_fit.cpp sweep_job.cpp sweep_manifest.cpp frame_states.cpp time_flag.cpp camera_metadata.cpp export_camera_job.cpp export_mesh_job.cpp audio_jobs.cpp)
target_link_libraries(fracaleido_job
  PUBLIC fracaleido_core fracaleido_timeline fracaleido_render fracaleido_output fracaleido_color fracaleido_export
  PRIVATE fracaleido_audio Threads::Threads fracaleido_warnings)
