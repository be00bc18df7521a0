#include "audio/analysis.h"

#include <fftw3.h>

#include <pthread.h>

extern "C" {
#include <aubio/aubio.h>
extern pthread_mutex_t aubio_fftw_mutex;
}

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

namespace fracaleido::audio {
namespace {

// FFTW's planner is not thread-safe (execution of a plan is), and aubio plans on the same
// library under its own mutex, which libaubio exports but no header declares: plan under that.
struct PlannerLock {
  PlannerLock() { pthread_mutex_lock(&aubio_fftw_mutex); }
  ~PlannerLock() { pthread_mutex_unlock(&aubio_fftw_mutex); }
  PlannerLock(const PlannerLock&) = delete;
  PlannerLock& operator=(const PlannerLock&) = delete;
};

struct FftwfFree {
  void operator()(void* p) const { fftwf_free(p); }
};
struct PlanDestroy {
  void operator()(fftwf_plan_s* plan) const {
    const PlannerLock lock;
    fftwf_destroy_plan(plan);
  }
};

std::vector<float> hann(int size) {
  std::vector<float> w(static_cast<size_t>(size));
  for (int i = 0; i < size; ++i)
    w[static_cast<size_t>(i)] = static_cast<float>(0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / size));
  return w;
}

// The FFT bins the band covers: [first, last], never empty.
std::pair<int, int> binsOf(double lowHz, double highHz, int sampleRate, int window) {
  const double binHz = static_cast<double>(sampleRate) / window;
  int first = static_cast<int>(std::ceil(lowHz / binHz));
  int last = static_cast<int>(std::floor(highHz / binHz));
  last = std::min(last, window / 2);
  if (first > last)
    first = last = std::clamp(static_cast<int>(std::lround((lowHz + highHz) / 2 / binHz)), 0, window / 2);
  return {first, last};
}

}  // namespace

// The power of two nearest to `seconds` of samples (in log terms), at least 256.
static int nearestPowerOfTwo(double seconds, int sampleRate) {
  int size = 256;
  while (size * 1.41421356 < seconds * sampleRate) size *= 2;
  return size;
}

AnalysisGrid analysisGrid(int sampleRate) {
  const int window = nearestPowerOfTwo(0.043, sampleRate);
  return {window, window / 8};
}

Series bandAmplitude(const std::vector<float>& mono, int sampleRate, double lowHz, double highHz) {
  const AnalysisGrid grid = analysisGrid(sampleRate);
  const int n = grid.window;
  const std::vector<float> weights = hann(n);
  const std::unique_ptr<float, FftwfFree> in(static_cast<float*>(fftwf_malloc(sizeof(float) * static_cast<size_t>(n))));
  const std::unique_ptr<fftwf_complex, FftwfFree> out(
      static_cast<fftwf_complex*>(fftwf_malloc(sizeof(fftwf_complex) * static_cast<size_t>(n / 2 + 1))));
  std::unique_ptr<fftwf_plan_s, PlanDestroy> plan;
  {
    const PlannerLock lock;
    plan.reset(fftwf_plan_dft_r2c_1d(n, in.get(), out.get(), FFTW_ESTIMATE));
  }
  const auto [first, last] = binsOf(lowHz, highHz, sampleRate, n);

  Series series;
  series.hopSeconds = static_cast<double>(grid.hop) / sampleRate;
  const auto length = static_cast<int64_t>(mono.size());
  const int64_t hops = length / grid.hop + 1;
  series.values.resize(static_cast<size_t>(hops));
  float largest = 0;
  for (int64_t j = 0; j < hops; ++j) {
    const int64_t start = j * grid.hop - n / 2;  // the window is centred on the hop's time
    for (int i = 0; i < n; ++i) {
      const int64_t s = start + i;
      in.get()[i] = s >= 0 && s < length ? mono[static_cast<size_t>(s)] * weights[static_cast<size_t>(i)] : 0.0f;
    }
    fftwf_execute(plan.get());
    double energy = 0;
    for (int k = first; k <= last; ++k) energy += out.get()[k][0] * out.get()[k][0] + out.get()[k][1] * out.get()[k][1];
    const auto amplitude = static_cast<float>(std::sqrt(energy));
    series.values[static_cast<size_t>(j)] = amplitude;
    largest = std::max(largest, amplitude);
  }
  // Below this the band holds only rounding noise: silence, not a signal to normalise.
  if (largest > 1e-6f)
    for (float& v : series.values) v /= largest;
  else
    std::fill(series.values.begin(), series.values.end(), 0.0f);
  return series;
}

Series follow(const Series& input, double attackSeconds, double releaseSeconds) {
  const auto rate = [&](double tau) { return tau > 0 ? 1 - std::exp(-input.hopSeconds / tau) : 1.0; };
  const double up = rate(attackSeconds), down = rate(releaseSeconds);
  Series out{input.hopSeconds, std::vector<float>(input.values.size())};
  double y = 0;
  for (size_t j = 0; j < input.values.size(); ++j) {
    const double x = input.values[j];
    y += (x > y ? up : down) * (x - y);
    out.values[j] = static_cast<float>(y);
  }
  return out;
}

double sampleAt(const Series& series, double t, double releaseSeconds) {
  if (series.values.empty() || t < 0) return 0;
  const double position = t / series.hopSeconds;
  const auto last = static_cast<double>(series.values.size() - 1);
  if (position >= last) {
    const double end = series.values.back();
    if (releaseSeconds <= 0) return position == last ? end : 0.0;
    return end * std::exp(-(t - last * series.hopSeconds) / releaseSeconds);
  }
  const auto j = static_cast<size_t>(position);
  const double f = position - static_cast<double>(j);
  return series.values[j] * (1 - f) + series.values[j + 1] * f;
}

std::vector<double> detectOnsets(const Series& amplitude, double threshold) {
  const std::vector<float>& a = amplitude.values;
  std::vector<double> flux(a.size(), 0.0);
  double largest = 0;
  for (size_t j = 1; j < a.size(); ++j) {
    flux[j] = std::max(0.0, static_cast<double>(a[j]) - a[j - 1]);
    largest = std::max(largest, flux[j]);
  }
  std::vector<double> onsets;
  if (largest <= 0) return onsets;
  for (double& f : flux) f /= largest;

  const auto hops = [&](double seconds) {
    return std::max<ptrdiff_t>(1, static_cast<ptrdiff_t>(std::lround(seconds / amplitude.hopSeconds)));
  };
  const ptrdiff_t peak = hops(0.03), around = hops(0.1), gap = hops(0.05);
  const auto n = static_cast<ptrdiff_t>(flux.size());
  ptrdiff_t lastOnset = -gap;
  for (ptrdiff_t j = 1; j < n; ++j) {
    const double f = flux[static_cast<size_t>(j)];
    if (f <= 0 || f < threshold || j - lastOnset < gap) continue;
    bool isPeak = true;
    double sum = 0;
    ptrdiff_t count = 0;
    for (ptrdiff_t k = std::max<ptrdiff_t>(0, j - around); k <= std::min(n - 1, j + around); ++k) {
      if (std::abs(k - j) <= peak && flux[static_cast<size_t>(k)] > f) isPeak = false;
      sum += flux[static_cast<size_t>(k)];
      ++count;
    }
    if (!isPeak || f - sum / static_cast<double>(count) < threshold) continue;
    onsets.push_back(static_cast<double>(j) * amplitude.hopSeconds);
    lastOnset = j;
  }
  return onsets;
}

std::vector<double> detectBeats(const std::vector<float>& mono, int sampleRate) {
  // aubio's tempo model is tuned for 1024-sample windows at 44.1 kHz (about 23 ms): keep that
  // duration at other rates, or its range of tempi shifts (at 22.05 kHz it locks on a third).
  const auto kWindow = static_cast<uint_t>(nearestPowerOfTwo(0.023, sampleRate));
  const uint_t kHop = kWindow / 2;
  struct TempoDelete {
    void operator()(aubio_tempo_t* t) const { del_aubio_tempo(t); }
  };
  struct VecDelete {
    void operator()(fvec_t* v) const { del_fvec(v); }
  };
  const std::unique_ptr<aubio_tempo_t, TempoDelete> tempo(
      new_aubio_tempo("default", kWindow, kHop, static_cast<uint_t>(sampleRate)));
  const std::unique_ptr<fvec_t, VecDelete> in(new_fvec(kHop)), out(new_fvec(1));
  std::vector<double> beats;
  if (!tempo || !in || !out) return beats;
  // A beat is reported as its position within the hop, which is 0 for a beat on the hop's first
  // sample: a new last-beat time is the reliable sign.
  uint_t lastBeat = 0, silentRun = 0;
  for (size_t start = 0; start < mono.size(); start += kHop) {
    for (uint_t i = 0; i < kHop; ++i) in->data[i] = start + i < mono.size() ? mono[start + i] : 0.0f;
    aubio_tempo_do(tempo.get(), in.get(), out.get());
    const uint_t beat = aubio_tempo_get_last(tempo.get());
    // In a silent break aubio keeps its clock running: no beat is heard there. (The gaps between
    // the hits of a beat are silent too, so only a second of silence counts as a break.)
    silentRun = aubio_silence_detection(in.get(), aubio_tempo_get_silence(tempo.get())) != 0 ? silentRun + kHop : 0;
    const bool inBreak = silentRun > static_cast<uint_t>(sampleRate);
    if (beat != lastBeat && !inBreak) beats.push_back(static_cast<double>(aubio_tempo_get_last_s(tempo.get())));
    lastBeat = beat;
  }
  return beats;
}

double pulseAt(const std::vector<double>& events, double t, double releaseSeconds) {
  const auto after = std::upper_bound(events.begin(), events.end(), t);
  if (after == events.begin()) return 0;
  return std::exp(-(t - *(after - 1)) / releaseSeconds);
}

}  // namespace fracaleido::audio
