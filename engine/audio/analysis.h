#pragma once
// What a drive reads from the audio (docs/audio.md, "How the envelope is made"): a band's
// amplitude on a fine grid of window centres, its attack/release envelope, onsets from the
// band's spectral flux, and beats (aubio's tempo tracker). Times here are the audio's own,
// seconds from its first sample; the timeline maps its time onto them (offset).
#include <vector>

namespace fracaleido::audio {

// Values at times index * hopSeconds.
struct Series {
  double hopSeconds = 0;
  std::vector<float> values;
};

// The analysis grid for a sample rate: a Hann window of the power of two nearest to 43 ms
// (2048 samples at 44.1 and 48 kHz), every eighth of a window (about 5 ms).
struct AnalysisGrid {
  int window = 0;  // samples, a power of two
  int hop = 0;     // samples
};
AnalysisGrid analysisGrid(int sampleRate);

// The band [lowHz, highHz]'s amplitude (the square root of its spectral energy) in the window
// centred at each hop, over the whole signal, normalised so that its largest value is 1 (all
// zero for silence). A band narrower than one FFT bin takes the bin nearest its centre.
Series bandAmplitude(const std::vector<float>& mono, int sampleRate, double lowHz, double highHz);

// A peak follower: rises towards the input with time constant attack, falls with release
// (seconds; 0: at once).
Series follow(const Series& input, double attackSeconds, double releaseSeconds);

// The value at t by linear interpolation; before the first value 0, after the last one it
// decays from it with `releaseSeconds` (0: holds 0), as the follower would on silence.
double sampleAt(const Series& series, double t, double releaseSeconds);

// Onsets: times where the band's positive amplitude change (its spectral flux, normalised to
// the largest) peaks at least `threshold` (0..1) above its mean over the surrounding 0.1 s,
// at least 50 ms apart.
std::vector<double> detectOnsets(const Series& amplitude, double threshold);

// Beat times from aubio's tempo tracker over the whole signal; none after a second of silence.
std::vector<double> detectBeats(const std::vector<float>& mono, int sampleRate);

// A decaying pulse train: exp(-(t - e) / release) for the latest event e <= t, 0 before the
// first; release > 0.
double pulseAt(const std::vector<double>& events, double t, double releaseSeconds);

}  // namespace fracaleido::audio
