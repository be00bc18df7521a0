#pragma once
// The AOV table: every extra channel an EXR carries beyond the colour (R G B A), one row per
// AOV. What reads it:
//  - FrameBuffers holds one plane per row (FrameBuffers::aovs[row]);
//  - engine/render/readback.cpp unpacks each row from the shade pass's output image `image`,
//    components `component`.. (rgba32f texels), and render/memory_budget.cpp counts those
//    images (kAovImages) as FrameRenderer allocates them;
//  - shader::shadeBindings declares shaders/shade.comp's AOV images (kAovImageNames), which
//    it fills and accumulates by the row's rule (`samples`);
//  - the EXR writer (engine/output/image_writer.cpp) writes each row's channels, in the
//    table's order;
//  - docs/shading.md's AOV table is aovTableMarkdown() (tests/core/aovs_test.cpp holds it to it).
// A new AOV is the shade pass's code that produces it and one row here; a new output image
// also takes its name in kAovImageNames.
#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace fracaleido {

// How an AOV's channels are stored in the EXR (the renderer computes every one in float).
enum class AovPrecision { Half, Float };

// How the samples of a pixel combine (render.samples > 1): averaged like colour, or taken
// from the front-most hit, for data that an average across a silhouette would turn into
// nonsense (docs/shading.md, "Anti-aliasing").
enum class AovSamples { Average, FrontMost };

struct Aov {
  std::string_view name;  // as the docs and the code call it: the EXR layer ("N"), or the one channel ("Z")
  // The EXR channel of each component, in the order the components are stored (up to 4; the
  // rest empty). A plane holds components() floats a pixel, interleaved.
  std::array<std::string_view, 4> channels;
  AovPrecision precision;
  AovSamples samples;
  // Where the shade pass leaves it: output image `image` of the AOV images (kAovImageNames;
  // 0 is the first after the colour), components component..component + components() - 1 of
  // its rgba32f texel.
  int image;
  int component;
  std::string_view pass;     // the pass that computes the values (docs/architecture.md, "Passes")
  std::string_view meaning;  // one line for docs/shading.md
  // Whether it is an RGB colour (3 components, linear Rec.709 as rendered): job::ColorSetup
  // then converts it to the working space with the colour. Not for data (positions, normals).
  bool color = false;

  constexpr int components() const {
    int n = 0;
    while (n < static_cast<int>(channels.size()) && !channels[static_cast<size_t>(n)].empty()) ++n;
    return n;
  }
};

// In the order OpenImageIO reads an EXR back (OpenEXR stores channels sorted by name; OIIO
// returns R G B A Z, then the other channels without a layer by name, then the layers by
// name), which is the order the writer writes them in, so the written and the read-back
// ImageSpec are the same; a static_assert below holds the table to that order.
// Depth and step counts need more than half's 11 bits of mantissa (and its 65504 limit).
inline constexpr std::array kAovs = {
    Aov{.name = "Z",
        .channels = {"Z"},
        .precision = AovPrecision::Float,
        .samples = AovSamples::FrontMost,
        .image = 1,
        .component = 0,
        .pass = "march",
        .meaning = "camera-space depth along the view axis; +inf where nothing was hit"},
    Aov{.name = "AO",
        .channels = {"AO"},
        .precision = AovPrecision::Half,
        .samples = AovSamples::Average,
        .image = 0,
        .component = 3,
        .pass = "surface (`ao.mode: de`) or HBAO and its blur",
        .meaning = "ambient occlusion, 1 = unoccluded (also where nothing was hit)"},
    Aov{.name = "shadow",
        .channels = {"shadow"},
        .precision = AovPrecision::Half,
        .samples = AovSamples::Average,
        .image = 1,
        .component = 2,
        .pass = "shadow",
        .meaning = "how much of light 0 reaches the hit (1 lit, 0 in its shadow; 1 where nothing was hit or the light "
                   "has no shadows)"},
    Aov{.name = "steps",
        .channels = {"steps"},
        .precision = AovPrecision::Float,
        .samples = AovSamples::Average,
        .image = 1,
        .component = 1,
        .pass = "cone and march",
        .meaning = "march steps taken (DE evaluations; 0 where the ray misses the fractal's bounding sphere)"},
    Aov{.name = "N",
        .channels = {"N.X", "N.Y", "N.Z"},
        .precision = AovPrecision::Half,
        .samples = AovSamples::FrontMost,
        .image = 2,
        .component = 0,
        .pass = "surface",
        .meaning = "world-space unit normal; 0 where nothing was hit"},
    Aov{.name = "P",
        .channels = {"P.X", "P.Y", "P.Z"},
        .precision = AovPrecision::Float,
        .samples = AovSamples::FrontMost,
        .image = 4,
        .component = 0,
        .pass = "shade",
        .meaning = "world-space position of the hit (camera position + t · ray direction); 0 where nothing was hit"},
    Aov{.name = "albedo",
        .channels = {"albedo.R", "albedo.G", "albedo.B"},
        .precision = AovPrecision::Half,
        .samples = AovSamples::Average,
        .image = 0,
        .component = 0,
        .pass = "shade (from the trap values)",
        .meaning = "linear surface colour before lighting; 0 where nothing was hit",
        .color = true},
    // Trap distances can be large and small at once; weights are 0..1: float keeps both exact enough.
    Aov{.name = "trap",
        .channels = {"trap.X", "trap.Y", "trap.Z"},
        .precision = AovPrecision::Float,
        .samples = AovSamples::FrontMost,
        .image = 3,
        .component = 0,
        .pass = "surface",
        .meaning = "`orbit_trap`: the weights w; classic traps: the trap distance in `trap.X` (Y, Z 0); `solid`: 0"},
};

// The row named `name` (a compile-time error when there is none).
consteval size_t aovIndex(std::string_view name) {
  for (size_t i = 0; i < kAovs.size(); ++i)
    if (kAovs[i].name == name) return i;
  throw "no AOV of that name in kAovs";
}

// The rows that code names (the writer needs Z; tests).
// Conveniences found by name: a new row needs none.
namespace aov {
inline constexpr size_t kDepth = aovIndex("Z");
inline constexpr size_t kAo = aovIndex("AO");
inline constexpr size_t kShadow = aovIndex("shadow");
inline constexpr size_t kSteps = aovIndex("steps");
inline constexpr size_t kNormal = aovIndex("N");
inline constexpr size_t kPosition = aovIndex("P");
inline constexpr size_t kAlbedo = aovIndex("albedo");
inline constexpr size_t kTrap = aovIndex("trap");
}  // namespace aov

// The shade pass's AOV output images: one more than the highest `image` of a row.
inline constexpr size_t kAovImages = [] {
  size_t images = 0;
  for (const Aov& row : kAovs) images = std::max(images, static_cast<size_t>(row.image) + 1);
  return images;
}();

// The shade pass's names of those images, in `image` order (shaders/shade.comp uses them; the
// generated declarations come from here: shader::shadeBindings). A row with a new image adds
// its name here.
inline constexpr std::array<std::string_view, kAovImages> kAovImageNames = {"accAlbedo", "accSurface", "accNormal",
                                                                            "accTrap", "accPosition"};
static_assert(std::ranges::none_of(kAovImageNames, [](std::string_view name) { return name.empty(); }),
              "kAovImageNames: every AOV image needs its name");

namespace aov_detail {

constexpr std::string_view layerOf(std::string_view channel) {
  const size_t dot = channel.find('.');
  return dot == std::string_view::npos ? std::string_view() : channel.substr(0, dot);
}

// Rows with their channels: each of one layer (the row's name) or a single channel of that
// name, 1..4 components that fit their rgba32f texel, each image component used by at most one
// row and every image by one at least; names unique.
constexpr bool rowsAreWellFormed() {
  std::array<std::array<bool, 4>, kAovImages> used{};
  for (size_t i = 0; i < kAovs.size(); ++i) {
    const Aov& row = kAovs[i];
    const int n = row.components();
    if (n < 1 || row.image < 0 || row.component < 0 || row.component + n > 4) return false;
    for (int c = n; c < 4; ++c)
      if (!row.channels[static_cast<size_t>(c)].empty()) return false;
    if (n == 1 && (row.channels[0] != row.name || !layerOf(row.name).empty())) return false;
    for (int c = 0; n > 1 && c < n; ++c)
      if (layerOf(row.channels[static_cast<size_t>(c)]) != row.name) return false;
    for (int c = 0; c < n; ++c) {
      bool& slot = used[static_cast<size_t>(row.image)][static_cast<size_t>(row.component + c)];
      if (slot) return false;
      slot = true;
    }
    for (size_t j = 0; j < i; ++j)
      if (kAovs[j].name == row.name) return false;
    if (row.pass.empty() || row.meaning.empty() || (row.color && n != 3)) return false;
  }
  for (const auto& image : used)
    if (!image[0] && !image[1] && !image[2] && !image[3]) return false;
  return true;
}

// OIIO's read-back order: Z first (the EXR's z channel), then the channels without a layer
// by name, then the layers by name (std::string_view compares bytes, as OpenEXR sorts).
constexpr bool inReadBackOrder() {
  if (kAovs.empty() || kAovs[0].name != "Z") return false;
  for (size_t i = 2; i < kAovs.size(); ++i) {
    const Aov &a = kAovs[i - 1], &b = kAovs[i];
    const bool aLayer = a.components() > 1, bLayer = b.components() > 1;
    if (aLayer && !bLayer) return false;
    if (aLayer == bLayer && !(a.name < b.name)) return false;
  }
  return true;
}

}  // namespace aov_detail

static_assert(aov_detail::rowsAreWellFormed(), "kAovs: a row's channels, components or image slots are wrong");
static_assert(aov_detail::inReadBackOrder(), "kAovs: rows must come in OIIO's read-back order (Z, channels, layers)");

// The EXR channel type's name in the docs ("half", "float").
std::string_view precisionName(AovPrecision precision);

// docs/shading.md's AOV table: R G B and A, then one row per AOV (channels, type, meaning,
// the pass that computes it, how samples combine). Markdown, ending in a newline.
std::string aovTableMarkdown();

}  // namespace fracaleido
