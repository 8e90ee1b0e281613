// The Foxglove WebSocket protocol pieces of helmsman-bridge: the server's JSON messages, the
// binary message-data frame, a client's subscription table and its answers to bad input,
// and the channels the bridge offers from the contract.
#include "protocol.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "helmsman/config/reader.hpp"
#include "helmsman/contract/contract.hpp"
#include "settings.hpp"

namespace helmsman::bridge_service {
namespace {

using nlohmann::json;

const std::vector<Channel> kChannels = {
    {1, "helmsman/vessel_state", "helmsman::msg::VesselState", "module helmsman { };"},
    {2, "helmsman/plan_status", "helmsman::msg::PlanStatus", "module helmsman { };"},
    {3, "/scene", "foxglove::SceneUpdate", "module foxglove { };"}};

json only_status(const std::vector<std::string>& replies) {
  EXPECT_EQ(replies.size(), 1u);
  return replies.empty() ? json{} : json::parse(replies[0]);
}

TEST(BridgeProtocol, ServerInfoNamesTheServerAndNoCapabilities) {
  const json j = json::parse(server_info("helmsman-bridge", "42"));
  EXPECT_EQ(j["op"], "serverInfo");
  EXPECT_EQ(j["name"], "helmsman-bridge");
  EXPECT_EQ(j["sessionId"], "42");
  EXPECT_TRUE(j["capabilities"].is_array() && j["capabilities"].empty());
}

TEST(BridgeProtocol, AdvertiseGivesEveryChannelCdrWithTheOmgidlSchema) {
  const json j = json::parse(advertise(kChannels));
  EXPECT_EQ(j["op"], "advertise");
  ASSERT_EQ(j["channels"].size(), 3u);
  EXPECT_EQ(j["channels"][2]["schema"], "module foxglove { };") << "each channel its own schema";
  const json& c = j["channels"][1];
  EXPECT_EQ(c["id"], 2);
  EXPECT_EQ(c["topic"], "helmsman/plan_status");
  EXPECT_EQ(c["encoding"], "cdr");
  EXPECT_EQ(c["schemaName"], "helmsman::msg::PlanStatus");
  EXPECT_EQ(c["schema"], "module helmsman { };");
  EXPECT_EQ(c["schemaEncoding"], "omgidl");
}

TEST(BridgeProtocol, StatusCarriesItsLevelNumber) {
  const json j = json::parse(status(StatusLevel::kError, "bad"));
  EXPECT_EQ(j["op"], "status");
  EXPECT_EQ(j["level"], 2);
  EXPECT_EQ(j["message"], "bad");
  EXPECT_EQ(json::parse(status(StatusLevel::kWarning, "w"))["level"], 1);
}

TEST(BridgeProtocol, MessageDataIsOpcodeSubscriptionTimeAndPayloadLittleEndian) {
  const std::vector<std::uint8_t> cdr = {0x00, 0x01, 0x00, 0x00, 0xAB};
  const auto f = message_data(0x04030201u, 0x0807060504030201ull, cdr);
  const std::vector<std::uint8_t> expected = {0x01, 0x01, 0x02, 0x03, 0x04, 0x01, 0x02, 0x03, 0x04,
                                              0x05, 0x06, 0x07, 0x08, 0x00, 0x01, 0x00, 0x00, 0xAB};
  EXPECT_EQ(f, expected);
  EXPECT_EQ(message_data(7, 0, std::vector<std::uint8_t>{}).size(), 13u);
}

TEST(BridgeSubscriptions, SubscribeAndUnsubscribe) {
  ClientSubscriptions c(kChannels);
  EXPECT_TRUE(c.subscriptions_of(1).empty());
  EXPECT_TRUE(c.handle_text(R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":2},)"
                            R"({"id":5,"channelId":1}]})")
                  .empty());
  EXPECT_EQ(c.subscriptions_of(2), std::vector<std::uint32_t>{0});
  EXPECT_EQ(c.subscriptions_of(1), std::vector<std::uint32_t>{5});
  EXPECT_TRUE(c.handle_text(R"({"op":"unsubscribe","subscriptionIds":[0]})").empty());
  EXPECT_TRUE(c.subscriptions_of(2).empty());
  EXPECT_EQ(c.size(), 1u);
}

TEST(BridgeSubscriptions, BadInputIsAnErrorStatusAndChangesNothing) {
  ClientSubscriptions c(kChannels);
  for (const char* bad : {"not json", "{\"op\":", "[1,2]", "{}", R"({"op":7})", R"({"op":"nope"})",
                          R"({"op":"subscribe"})", R"({"op":"subscribe","subscriptions":{}})",
                          R"({"op":"subscribe","subscriptions":[7]})",
                          R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})",
                          R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1.5}]})",
                          R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})",
                          R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":99}]})",
                          R"({"op":"unsubscribe","subscriptionIds":"x"})",
                          R"({"op":"unsubscribe","subscriptionIds":[null]})"}) {
    const json s = only_status(c.handle_text(bad));
    EXPECT_EQ(s["op"], "status") << bad;
    EXPECT_EQ(s["level"], 2) << bad;
  }
  EXPECT_EQ(c.size(), 0u);
  EXPECT_NE(only_status(c.handle_text(
                R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":99}]})"))["message"]
                .get<std::string>()
                .find("unknown channel id 99"),
            std::string::npos);
  EXPECT_EQ(json::parse(c.handle_binary().at(0))["level"], 2);
  const json text_error = only_status(c.handle_text(std::string("\xff\xfe", 2)));
  EXPECT_EQ(text_error["level"], 2);
}

TEST(BridgeSubscriptions, ADuplicateIdOrChannelIsRejectedTheRestApplies) {
  ClientSubscriptions c(kChannels);
  const auto replies = c.handle_text(
      R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1},{"id":1,"channelId":2},)"
      R"({"id":2,"channelId":1},{"id":3,"channelId":2}]})");
  EXPECT_EQ(replies.size(), 2u);
  EXPECT_EQ(c.subscriptions_of(1), std::vector<std::uint32_t>{1});
  EXPECT_EQ(c.subscriptions_of(2), std::vector<std::uint32_t>{3});
  const json w = only_status(c.handle_text(R"({"op":"unsubscribe","subscriptionIds":[9]})"));
  EXPECT_EQ(w["level"], 1) << "unsubscribing twice is harmless: a warning";
}

TEST(BridgeSettings, DefaultsAndChannelsFromTheContract) {
  auto reader = config::Reader::from_string("{}", "bridge.yaml");
  const BridgeSettings s = read_settings(reader, HELMSMAN_SOURCE_DIR);
  EXPECT_EQ(s.port, 8765);
  EXPECT_EQ(s.bind_address, "127.0.0.1");
  const auto& contract = contract::embedded();
  const auto channels = select_channels(contract, s, "idl");
  EXPECT_EQ(channels.size(), contract.subscribed_by("bridge").size() - 1) << "no camera by default";
  for (std::size_t i = 0; i < channels.size(); ++i) {
    EXPECT_EQ(channels[i].id, i + 1);
    EXPECT_EQ(channels[i].schema_name, contract.topic(channels[i].topic).type);
    EXPECT_NE(channels[i].topic, "helmsman/camera_frame");
    EXPECT_EQ(channels[i].schema, "idl");
  }
  EXPECT_DOUBLE_EQ(s.scene_rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(s.datum.latitude_deg, 52.0);
  EXPECT_TRUE(std::filesystem::exists(s.web_dir + "/index.html")) << s.web_dir;
  const auto scene = scene_channels(12);
  ASSERT_EQ(scene.size(), 2u);
  EXPECT_EQ(scene[0].id, 12u);
  EXPECT_EQ(scene[0].topic, "/scene");
  EXPECT_EQ(scene[1].schema_name, "foxglove::LocationFix");
  EXPECT_NE(scene[0].schema.find("struct SceneUpdate"), std::string::npos);
  EXPECT_EQ(scene[0].schema.find("#include"), std::string::npos);
}

TEST(BridgeSettings, ChosenTopicsAndBadValues) {
  auto reader = config::Reader::from_string(
      "{port: 9000, topics: [helmsman/plan_status, helmsman/vessel_state]}", "bridge.yaml");
  const BridgeSettings s = read_settings(reader, HELMSMAN_SOURCE_DIR);
  const auto channels = select_channels(contract::embedded(), s, "idl");
  ASSERT_EQ(channels.size(), 2u);
  EXPECT_EQ(channels[0].topic, "helmsman/plan_status");
  EXPECT_EQ(channels[1].id, 2u);
  BridgeSettings unknown;
  unknown.topics = {"helmsman/nothing"};
  EXPECT_THROW(select_channels(contract::embedded(), unknown, "idl"), std::invalid_argument);
  auto bad_port = config::Reader::from_string("{port: 70000}", "bridge.yaml");
  EXPECT_THROW(read_settings(bad_port, HELMSMAN_SOURCE_DIR), config::ConfigError);
  for (const char* bad :
       {"{scene_rate_hz: 0}", "{datum: {latitude_deg: 91}}", "{own_ship: {length_m: -1}}",
        "{web_index: nowhere/index.html}", "{own_ship: {draught_m: 1}}"}) {
    auto r = config::Reader::from_string(bad, "bridge.yaml");
    EXPECT_THROW(
        {
          read_settings(r, HELMSMAN_SOURCE_DIR);
          r.finish();
        },
        config::ConfigError)
        << bad;
  }
  auto empty = config::Reader::from_string("{bind_address: ''}", "bridge.yaml");
  EXPECT_THROW(read_settings(empty, HELMSMAN_SOURCE_DIR), config::ConfigError);
}

}  // namespace
}  // namespace helmsman::bridge_service
