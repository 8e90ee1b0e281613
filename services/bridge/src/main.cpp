// helmsman-bridge: the contract topics live over the Foxglove WebSocket protocol.
#include "bridge_service.hpp"

int main(int argc, char** argv) {
  return helmsman::node::run<helmsman::bridge_service::BridgeService>(
      argc, argv,
      "Live view: a Foxglove WebSocket server (foxglove.websocket.v1) advertising the contract\n"
      "topics with their omgidl schemas and forwarding samples as cdr, as on the wire.");
}
