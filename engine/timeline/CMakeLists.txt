add_library(fracaleido_timeline STATIC parse.cpp yaml_reader.cpp text.cpp evaluate.cpp
  easing.cpp interpolation.cpp spherical.cpp camera_path.cpp track.cpp track_reader.cpp eval_json.cpp path_safety.cpp
  overrides.cpp text_edit.cpp sweep_file.cpp sweep_variants.cpp audio_drive.cpp audio_reader.cpp bake_audio.cpp)
# fracaleido_shader_abi (header only): FRAC_MAX_OPERATORS, the one bound on the operator count.
target_link_libraries(fracaleido_timeline
  PUBLIC fracaleido_core fracaleido_scene fracaleido_fractal fracaleido_audio
  PRIVATE yaml-cpp fracaleido_shader_abi fracaleido_warnings)
