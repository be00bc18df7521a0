#include "timeline/audio_reader.h"

#include <filesystem>

#include "audio/audio_cache.h"
#include "timeline/text.h"

namespace fracaleido::timeline::detail {
namespace {

constexpr std::string_view kAudioKeys[] = {"file", "offset", "sha256"};
constexpr std::string_view kDriveKeys[] = {"band", "onset", "beat", "gain", "attack", "release", "threshold"};

double readSignedSeconds(const Field& field) {
  const std::optional<double> t = field.node.IsScalar() ? parseSignedSeconds(field.node.Scalar()) : std::nullopt;
  if (!t) fail(field, "expected a time in seconds (1.5s or -1.5), got " + describe(field.node));
  return *t;
}

// A time constant: 0.01s or 0.01, at least 0.
double readTimeConstant(const Field& field) {
  const std::optional<double> t = field.node.IsScalar() ? parseSignedSeconds(field.node.Scalar()) : std::nullopt;
  if (!t) fail(field, "expected a time in seconds (0.25s or 0.25), got " + describe(field.node));
  if (*t < 0) fail(field, "must be at least 0 seconds, got " + field.node.Scalar());
  return *t;
}

bool isHexDigest(const std::string& text) {
  if (text.size() != 64) return false;
  for (const char c : text)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

// [low, high] in Hz within 0..Nyquist of the file.
std::pair<double, double> readBand(const Field& field, const audio::LoadedAudio& loaded, const std::string& file) {
  requireSequence(field, 2, "a band [low, high] in Hz");
  const Field lowField = element(field, 0), highField = element(field, 1);
  const double low = readNumber(lowField), high = readNumber(highField);
  const std::string nyquist = formatNumber(loaded.nyquistHz()) + " Hz, half of " + file + "'s " +
                              std::to_string(loaded.clip().sampleRate) + " Hz";
  if (low < 0) fail(lowField, "must be at least 0 Hz, got " + lowField.node.Scalar());
  if (low > loaded.nyquistHz())
    fail(lowField, "is above the Nyquist frequency (" + nyquist + "), got " + lowField.node.Scalar());
  if (high > loaded.nyquistHz())
    fail(highField, "is above the Nyquist frequency (" + nyquist + "), got " + highField.node.Scalar());
  if (!(high > low))
    fail(highField, "must be above the band's low end " + lowField.node.Scalar() + ", got " + highField.node.Scalar());
  return {low, high};
}

glm::dvec3 readGain(const Field& field, int components) {
  if (field.node.IsSequence()) {
    if (components == 1) fail(field, "expected a number (the value is a number), got a sequence");
    return glm::dvec3(readVec3(field));
  }
  return glm::dvec3(readNumber(field));
}

}  // namespace

std::optional<AudioSettings> readAudioFirst(const YAML::Node& root, const FileLoc& rootLoc,
                                            const std::string& displayPath, ReadContext& context) {
  if (!root.IsMap()) return std::nullopt;
  for (const auto& entry : root) {
    if (!entry.first.IsScalar() || entry.first.Scalar() != "audio") continue;
    const FileLoc keyLoc = locate(entry.first, rootLoc, &context);
    const Field map{entry.second, "audio", locate(entry.second, keyLoc, &context), &context};
    if (!map.node.IsMap()) fail(map, "expected a map {file: song.flac, offset: 0s}, got " + describe(map.node));
    AudioSettings settings;
    std::optional<Field> fileField, shaField;
    forEachEntry(map, kAudioKeys, [&](std::string_view key, const Field& value) {
      if (key == "file") {
        settings.file = Param<std::string>(readString(value), value.loc);
        fileField = value;
      } else if (key == "offset") {
        settings.offsetSeconds = Param<double>(readSignedSeconds(value), value.loc);
      } else {
        const std::string hash = readString(value);
        if (!isHexDigest(hash))
          fail(value, "expected a SHA-256 as 64 lowercase hex digits, got " + describe(value.node));
        settings.sha256 = Param<std::string>(hash, value.loc);
        shaField = value;
      }
    });
    if (!fileField) failMissingKey(map, "file");
    // Relative to the timeline's folder, as a user who writes `file: song.flac` beside it means.
    const std::filesystem::path written(settings.file.value);
    settings.path = written.is_absolute() ? written : std::filesystem::path(displayPath).parent_path() / written;
    std::error_code error;
    const bool there = std::filesystem::exists(settings.path, error);
    context.audio.written = true;
    context.audio.offsetSeconds = settings.offsetSeconds.value;
    context.audio.file = settings.file.value;
    context.audio.loc = map.loc;
    context.audio.fileLoc = fileField->loc;
    context.audio.path = settings.path;
    if (!there && settings.sha256) return settings;  // a baked timeline on a node without the file
    try {
      if (settings.sha256) {
        // The hash first: a replaced file is "changed", whatever it now holds. A baked timeline
        // is decoded only where a drive or a video reads it.
        const std::string actual = audio::sha256OfFile(settings.path);
        if (actual != settings.sha256->value)
          fail(*shaField, settings.file.value + " has changed since this timeline was baked: its SHA-256 is " + actual +
                              " (bake again, or put back the file it was baked from)");
      } else {
        context.audio.loaded = audio::loadAudio(settings.path);
      }
    } catch (const audio::AudioFileError& e) {
      fail(*fileField, settings.file.value + ": " + e.what());
    }
    settings.available = true;
    return settings;
  }
  return std::nullopt;
}

std::shared_ptr<const AudioDrive> readAudioDrive(const Field& field, TrackValue value, ValueRule rule, int components,
                                                 const std::string& valuePath) {
  const ReadContext::Audio noAudio;
  const ReadContext::Audio& audio = field.context ? field.context->audio : noAudio;
  if (!field.node.IsMap())
    fail(field, "expected a drive such as {band: [60, 250], gain: 0.3}, got " + describe(field.node));
  if (!audio.written) fail(field, "an audio drive needs the timeline's audio: {file: song.flac} (at the top level)");
  std::shared_ptr<const audio::LoadedAudio> loadedAudio = audio.loaded;
  if (!loadedAudio) {
    std::error_code error;
    if (!std::filesystem::exists(audio.path, error))
      fail(field, "reads the audio, but " + audio.file +
                      " is not here (this baked timeline needs it only for its sound: bake the drive too)");
    try {
      loadedAudio = audio::loadAudio(audio.path);  // cached: the next drive finds it decoded
    } catch (const audio::AudioFileError& e) {
      fail(audio.fileLoc, "audio.file", audio.file + ": " + e.what());
    }
  }
  const audio::LoadedAudio& loaded = *loadedAudio;

  AudioDriveSettings settings;
  settings.offsetSeconds = audio.offsetSeconds;
  std::optional<Field> sourceField, attackField, thresholdField, releaseField;
  forEachEntry(field, kDriveKeys, [&](std::string_view key, const Field& entry) {
    if (key == "band" || key == "onset" || key == "beat") {
      if (sourceField)
        fail(entry, "give one of band, onset or beat (" + sourceField->path.substr(sourceField->path.rfind('.') + 1) +
                        " is set " + whereWritten(sourceField->loc) + ")");
      sourceField = entry;
      if (key == "beat") {
        settings.source = AudioSource::Beat;
        settings.everyBeat = readInteger(entry, 1, 64);
      } else {
        settings.source = key == "band" ? AudioSource::Band : AudioSource::Onset;
        if (key == "onset" && isWord(entry, "all")) {
          settings.lowHz = 0;
          settings.highHz = loaded.nyquistHz();
        } else {
          std::tie(settings.lowHz, settings.highHz) = readBand(entry, loaded, audio.file);
        }
      }
    } else if (key == "gain") {
      settings.gain = readGain(entry, components);
    } else if (key == "attack") {
      settings.attackSeconds = readTimeConstant(entry);
      attackField = entry;
    } else if (key == "release") {
      settings.releaseSeconds = readTimeConstant(entry);
      releaseField = entry;
    } else {
      settings.threshold = readNumber(entry);
      if (settings.threshold < 0 || settings.threshold > 1)
        fail(entry, "must be between 0 and 1, got " + entry.node.Scalar());
      thresholdField = entry;
    }
  });
  if (!sourceField)
    fail(field, "missing what drives the value: band: [low, high], onset: [low, high] (or all), or beat: 1");
  const bool pulse = settings.source != AudioSource::Band;
  if (pulse && attackField)
    fail(*attackField,
         "attack shapes a band's envelope; onset and beat pulses rise at once (use release for their decay)");
  if (settings.source != AudioSource::Onset && thresholdField) fail(*thresholdField, "threshold applies to onset only");
  if (pulse && settings.releaseSeconds <= 0)
    fail(*releaseField, "a pulse needs a decay: must be greater than 0 seconds, got " + releaseField->node.Scalar());

  std::shared_ptr<const audio::Series> envelope;
  std::shared_ptr<const std::vector<double>> events;
  if (settings.source == AudioSource::Band) {
    envelope = std::make_shared<const audio::Series>(
        audio::follow(*loaded.band(settings.lowHz, settings.highHz), settings.attackSeconds, settings.releaseSeconds));
  } else if (settings.source == AudioSource::Onset) {
    events = std::make_shared<const std::vector<double>>(
        audio::detectOnsets(*loaded.band(settings.lowHz, settings.highHz), settings.threshold));
  } else {
    const std::vector<double>& beats = *loaded.beats();
    std::vector<double> every;
    for (size_t i = 0; i < beats.size(); i += static_cast<size_t>(settings.everyBeat)) every.push_back(beats[i]);
    events = std::make_shared<const std::vector<double>>(std::move(every));
  }
  return std::make_shared<const AudioDrive>(settings, std::move(envelope), std::move(events), value, rule, valuePath,
                                            field.loc);
}

}  // namespace fracaleido::timeline::detail
