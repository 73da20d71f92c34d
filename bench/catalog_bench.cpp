// The catalog at the size of a studio's fabric library: 1,000 fabric images
// (512 x 512 JPEG, made here: the four procedural weaves in 250
// colourways, each with its own speckle so that no two are the same bytes)
// added one by one with a title, tags and a composition, then searched.
// An add is what `toile catalog add-fabric` and import do: read, decode,
// hash, write the file (fsync), make the thumbnail, insert the rows in one
// transaction. Run on the machine's temporary folder.

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <chrono>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "toile/catalog/catalog.hpp"
#include "toile/catalog/ingest.hpp"
#include "toile/catalog/sha256.hpp"
#include "toile/image/image_io.hpp"
#include "toile/mapping/procedural_fabric.hpp"

namespace fs = std::filesystem;

namespace toile::catalog {
namespace {

constexpr int kFabrics = 1000;
const char* const kColours[] = {"red", "navy", "olive", "ochre", "plum"};
const char* const kFibres[] = {"100% cotton", "100% linen", "wool", "silk", "cotton, elastane"};

// The images, written once for every benchmark into a folder removed at exit.
struct Library {
  Library();
  ~Library() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;

  fs::path dir = fs::temp_directory_path() / ("toile-catalog-bench-" + std::to_string(getpid()));
  std::vector<fs::path> images;
  std::vector<AddOptions> options;
  std::vector<FabricData> data;
};

Library::Library() {
  fs::create_directories(dir);
  const std::vector<std::string> weaves = procedural_fabric_names();
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < kFabrics; ++i) {
    const std::string weave = weaves[static_cast<std::size_t>(i) % weaves.size()];
    char colours[32];
    std::snprintf(colours, sizeof colours, "%02x%02x%02x/%02x%02x%02x", byte(rng), byte(rng),
                  byte(rng), byte(rng), byte(rng), byte(rng));
    cv::Mat image;
    cv::resize(make_procedural_fabric(weave + ":colors=" + colours).bgr, image, {512, 512});
    cv::Mat speckle(image.size(), CV_8UC3);
    cv::randu(speckle, 0, 8);
    image += speckle;
    const fs::path path = dir / ("fabric-" + std::to_string(i) + ".jpg");
    save_image(path, image, 90);
    images.push_back(path);
    const std::string colour = kColours[i % 5];
    AddOptions o;
    o.title = colour + " " + weave + " " + std::to_string(i);
    o.tags = {weave, colour, i % 2 ? "summer" : "winter"};
    options.push_back(o);
    FabricData d;
    d.ppcm = 40;
    d.composition = kFibres[(i / 5) % 5];
    data.push_back(d);
  }
}

Library& library() {
  static Library lib;
  return lib;
}

// One iteration adds all 1,000 to a new catalog; the counter is per add.
void BM_AddFabrics(benchmark::State& state) {
  Library& lib = library();
  int run = 0;
  for (auto _ : state) {
    const fs::path dir = lib.dir / ("catalog-" + std::to_string(run++));
    const auto catalog = open_catalog(dir);
    for (int i = 0; i < kFabrics; ++i) {
      benchmark::DoNotOptimize(catalog->add_fabric(lib.images[i], lib.options[i], lib.data[i]));
    }
    state.PauseTiming();
    fs::remove_all(dir);
    state.ResumeTiming();
  }
  // Seconds per add (wall clock: the fsyncs wait without the CPU).
  state.counters["per_add"] = benchmark::Counter(
      kFabrics, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_AddFabrics)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The part of an add before anything is written: read, decode (the checks
// of every image toile reads) and hash.
void BM_ReadDecodeHash(benchmark::State& state) {
  Library& lib = library();
  std::size_t i = 0;
  for (auto _ : state) {
    cv::Mat decoded;
    const FileBytes f = read_image_file(lib.images[i++ % lib.images.size()], decoded);
    benchmark::DoNotOptimize(sha256_hex(f.bytes));
  }
}
BENCHMARK(BM_ReadDecodeHash)->Unit(benchmark::kMillisecond);

// The catalog the searches run on: the built-in fabrics and the 1,000.
Catalog& filled() {
  static const std::unique_ptr<Catalog> catalog = [] {
    Library& lib = library();
    auto c = open_catalog(lib.dir / "search");
    for (int i = 0; i < kFabrics; ++i) c->add_fabric(lib.images[i], lib.options[i], lib.data[i]);
    return c;
  }();
  return *catalog;
}

// Full-text searches: `query` and how many results it must find.
void BM_Search(benchmark::State& state, const char* query, std::size_t expected) {
  Catalog& catalog = filled();
  std::size_t found = 0;
  for (auto _ : state) {
    found = catalog.search(query, std::nullopt).size();
    benchmark::DoNotOptimize(found);
  }
  if (found != expected) {
    state.SkipWithError(("found " + std::to_string(found) + " results").c_str());
  }
  state.counters["results"] = static_cast<double>(found);
}
// A title's number: one result.
BENCHMARK_CAPTURE(BM_Search, one_title, "ochre dots 503", 1)->Unit(benchmark::kMicrosecond);
// A colour and a composition's word: 40 of 1,000.
BENCHMARK_CAPTURE(BM_Search, tag_and_fibre, "plum linen", 40)->Unit(benchmark::kMicrosecond);
// A prefix that matches a quarter of the 1,000 (and the built-in plaid).
BENCHMARK_CAPTURE(BM_Search, prefix_fifth, "pla", 251)->Unit(benchmark::kMicrosecond);

// List by kind and tag (no full text): 500 of 1,000.
void BM_ListByTag(benchmark::State& state) {
  Catalog& catalog = filled();
  std::size_t found = 0;
  for (auto _ : state) {
    found = catalog.list({Kind::kFabric, "summer"}).size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["results"] = static_cast<double>(found);
}
BENCHMARK(BM_ListByTag)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace toile::catalog

BENCHMARK_MAIN();
