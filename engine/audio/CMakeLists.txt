# Audio for drives and soundtracks: decoding through libav, band envelopes through FFTW, beats
# through aubio (docs/audio.md). The libraries stay inside this module's .cpp files.
add_library(fracaleido_audio STATIC audio_file.cpp analysis.cpp audio_cache.cpp)
target_link_libraries(fracaleido_audio PUBLIC fracaleido_core
  PRIVATE PkgConfig::AV PkgConfig::FFTW PkgConfig::AUBIO Threads::Threads fracaleido_warnings)
