# Recording of bus traffic: the MCAP container (writer and reader, zstd / lz4 chunks, CRCs,
# summary). Pure: no DDS, no clock.
find_package(PkgConfig REQUIRED)
pkg_check_modules(RECORDING_CODECS REQUIRED IMPORTED_TARGET libzstd liblz4 zlib)

helmsman_library(recording
  SOURCES src/wire.cpp src/writer.cpp src/reader.cpp
  PRIVATE PkgConfig::RECORDING_CODECS)

if(HELMSMAN_TESTS)
  helmsman_test(recording_test SOURCES test/mcap_test.cpp LIBS helmsman::recording)
endif()

helmsman_benchmark(recording_bench SOURCES bench/recording_bench.cpp
  LIBS helmsman::recording benchmark::benchmark)
