# The jobs: frame specs and the writer thread need no device; the render job runs on lavapipe.
fracaleido_test(job_tests SOURCES frame_spec_test.cpp writer_thread_test.cpp LIBS fracaleido_job)
fracaleido_test(job_gpu_tests SOURCES render_job_test.cpp render_session_test.cpp camera_blur_test.cpp exr_camera_test.cpp LIBS fracaleido_job OpenImageIO::OpenImageIO LABEL gpu)
# Sweeps: the manifest's text, --shard and variant names (no device).
fracaleido_test(sweep_job_tests SOURCES sweep_manifest_test.cpp LIBS fracaleido_job)
fracaleido_test(sweep_job_gpu_tests SOURCES sweep_job_test.cpp LIBS fracaleido_job LABEL gpu)
