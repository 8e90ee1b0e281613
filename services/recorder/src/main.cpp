// helmsman-recorder: every contract topic (or a chosen set) into an MCAP file.
#include "recorder_service.hpp"

int main(int argc, char** argv) {
  return helmsman::node::run<helmsman::recorder_service::RecorderService>(
      argc, argv,
      "Records contract topics into MCAP (omgidl schemas, cdr messages as on the wire,\n"
      "zstd or lz4 chunks). SIGTERM closes the file; a kill loses at most the open chunk.");
}
