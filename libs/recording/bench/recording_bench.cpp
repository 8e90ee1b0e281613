// Recording throughput: messages through McapWriter into memory, per chunk compression,
// with payloads shaped like the bus traffic (a 200-byte state, a 4 kB plan of slowly
// changing doubles). Counters: bytes/s of payload and the file size over the payload.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "helmsman/recording/mcap.hpp"

namespace hr = helmsman::recording;

namespace {

std::vector<std::byte> payload(std::size_t bytes, int seed) {
  std::vector<std::byte> out(bytes);
  for (std::size_t i = 0; i + 8 <= bytes; i += 8) {
    const double v = 10.0 * std::sin(0.01 * static_cast<double>(i + seed)) + 0.001 * seed;
    std::memcpy(out.data() + i, &v, 8);
  }
  return out;
}

// Counts and drops the bytes, as a file would take them (a growing buffer would measure
// page faults instead of the writer).
struct CountingSink final : hr::ByteSink {
  std::uint64_t bytes = 0;
  void write(std::span<const std::byte> b) override {
    benchmark::DoNotOptimize(b.data());
    bytes += b.size();
  }
};

void BM_Record(benchmark::State& state) {
  const auto compression = static_cast<hr::Compression>(state.range(0));
  const auto size = static_cast<std::size_t>(state.range(1));
  std::vector<std::vector<std::byte>> samples;
  for (int i = 0; i < 64; ++i) samples.push_back(payload(size, i));
  std::uint64_t payload_bytes = 0, file_bytes = 0;
  for (auto _ : state) {
    CountingSink sink;
    hr::WriterOptions o;
    o.compression = compression;
    hr::McapWriter w(sink, o);
    const auto ch = w.add_channel(w.add_schema("T", "omgidl", "struct T {};"), "t", "cdr");
    for (std::uint32_t i = 0; i < 2000; ++i) {
      w.write(ch, i, 1'000'000ull * i, 1'000'000ull * i, samples[i % samples.size()]);
    }
    w.close();
    payload_bytes += 2000 * size;
    file_bytes += sink.bytes;
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(payload_bytes));
  state.counters["file_over_payload"] =
      static_cast<double>(file_bytes) / static_cast<double>(payload_bytes);
}
BENCHMARK(BM_Record)
    ->ArgsProduct({{static_cast<int>(hr::Compression::kNone),
                    static_cast<int>(hr::Compression::kZstd),
                    static_cast<int>(hr::Compression::kLz4)},
                   {200, 4096}})
    ->ArgNames({"compression", "bytes"})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
