// helmsman-contract: inspect and check the topic contract (idl/topics.yaml).
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "helmsman/cli/cli.hpp"
#include "helmsman/config/reader.hpp"
#include "helmsman/contract/contract.hpp"
#include "helmsman/contract/security.hpp"

namespace {

using helmsman::contract::Contract;

struct Pair {
  std::string topic, publisher, subscriber;
  std::vector<std::string> reasons;
};

std::vector<Pair> incompatible_pairs(const Contract& c) {
  std::vector<Pair> out;
  for (const auto& t : c.topics) {
    for (const auto& p : t.publishers) {
      for (const auto& s : t.subscribers) {
        auto why = helmsman::contract::incompatibilities(p.qos, s.qos);
        if (!why.empty()) out.push_back({t.name, p.service, s.service, why});
      }
    }
  }
  return out;
}

// Replaces the text between the README's topic-table markers.
int update_readme(const Contract& c, const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << "helmsman-contract: cannot read " << path << "\n";
    return 2;
  }
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string begin = "<!-- topic-table:begin -->\n", end = "<!-- topic-table:end -->";
  auto b = text.find(begin), e = text.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b) {
    std::cerr << "helmsman-contract: " << path << " has no topic-table markers\n";
    return 2;
  }
  text.replace(b + begin.size(), e - b - begin.size(), helmsman::contract::markdown_table(c));
  std::ofstream(path) << text;
  std::cerr << "helmsman-contract: topic table in " << path << " updated\n";
  return 0;
}

int check(const Contract& c, bool json) {
  auto bad = incompatible_pairs(c);
  if (json) {
    nlohmann::json j{{"topics", c.topics.size()}, {"compatible", bad.empty()}};
    j["incompatible_pairs"] = nlohmann::json::array();
    for (const auto& b : bad) {
      j["incompatible_pairs"].push_back({{"topic", b.topic},
                                         {"publisher", b.publisher},
                                         {"subscriber", b.subscriber},
                                         {"reasons", b.reasons}});
    }
    std::cout << j.dump() << "\n";
  }
  for (const auto& b : bad) {
    std::cerr << b.topic << ": " << b.publisher << " -> " << b.subscriber << ": "
              << b.reasons.front() << "\n";
  }
  std::cerr << c.topics.size() << " topics, " << bad.size() << " incompatible pairs\n";
  return bad.empty() ? 0 : 1;
}

int topics(const Contract& c, bool json) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& t : c.topics) {
    j.push_back({{"name", t.name},
                 {"type", t.type},
                 {"reliability", to_string(t.qos.reliability)},
                 {"durability", to_string(t.qos.durability)},
                 {"history_depth", t.qos.history_depth},
                 {"deadline_s", t.qos.deadline_s},
                 {"lifespan_s", t.qos.lifespan_s}});
    if (!json) std::cout << t.name << "  " << t.type << "\n";
  }
  if (json) std::cout << nlohmann::json{{"topics", j}}.dump() << "\n";
  return 0;
}

std::string iso_utc(std::chrono::system_clock::time_point t) {
  const std::time_t s = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

bool write_text(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  out << text;
  return static_cast<bool>(out);
}

// The unsigned governance (DIR/governance.xml) and one permissions document per role
// (DIR/roles/ROLE/permissions.xml); stdout: one line per role, "ROLE SUBJECT" (openssl -subj),
// for the script that issues the certificates and signs the documents.
int security_documents(const Contract& c, const std::string& dir, int days) {
  using namespace std::chrono;
  const auto now = system_clock::now();
  helmsman::contract::SecurityScope scope;
  scope.not_before = iso_utc(now - hours(1));  // tolerates a small clock skew between hosts
  scope.not_after = iso_utc(now + hours(24) * days);
  const std::filesystem::path root(dir);
  if (!write_text(root / "governance.xml", helmsman::contract::governance_xml(scope))) {
    std::cerr << "helmsman-contract: cannot write " << (root / "governance.xml") << "\n";
    return 2;
  }
  for (const auto& role : c.services) {
    const auto path = root / "roles" / role / "permissions.xml";
    if (!write_text(path, helmsman::contract::permissions_xml(c, role, scope))) {
      std::cerr << "helmsman-contract: cannot write " << path << "\n";
      return 2;
    }
    std::cout << role << " " << helmsman::contract::identity_subject_openssl(role) << "\n";
  }
  std::cerr << "helmsman-contract: governance and " << c.services.size()
            << " permissions documents in " << dir << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  namespace cli = helmsman::cli;
  cli::App app("helmsman-contract",
               "Inspect the Helmsman topic contract (default: the copy embedded at build time).",
               "0 ok, 1 a check failed, 2 bad usage or a bad contract file");
  std::string file, update;
  bool json = false;
  auto* table = app.add_subcommand(
      "table",
      "print the Markdown topic table (the README's \"Topic contract\" section), or rewrite it "
      "in place between the topic-table markers of README");
  table->add_option("--update", update, "the README to rewrite")->type_name("README");
  app.add_subcommand("check",
                     "validate the contract and the QoS compatibility of every "
                     "publisher/subscriber pair; exit 1 when a pair would not match");
  app.add_subcommand("topics", "list topics with type and QoS");
  std::string security_dir;
  int days = 365;
  auto* security = app.add_subcommand(
      "security",
      "write the DDS Security governance and one permissions document per role (unsigned "
      "XML; ./helmsman security init signs them); prints \"ROLE SUBJECT\" per role");
  security->add_option("--out", security_dir, "output directory")->required()->type_name("DIR");
  security->add_option("--days", days, "validity of the permissions [days] (default 365)")
      ->check(cli::integer(1, 36500));
  app.require_subcommand(1);
  app.add_option("--file", file, "read this contract file instead of the embedded one")
      ->type_name("PATH");
  cli::add_json(app, json);
  if (const auto code = app.parse_args(argc, argv)) return *code;
  const std::string command = app.command();
  try {
    Contract c =
        file.empty() ? helmsman::contract::embedded() : helmsman::contract::load_file(file);
    if (command == "table" && !update.empty()) return update_readme(c, update);
    if (command == "table") {
      std::cout << helmsman::contract::markdown_table(c);
      return 0;
    }
    if (command == "check") return check(c, json);
    if (command == "topics") return topics(c, json);
    if (command == "security") return security_documents(c, security_dir, days);
  } catch (const helmsman::config::ConfigError& e) {
    std::cerr << "helmsman-contract: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {  // a role name unfit for a file, an unwritable DIR
    std::cerr << "helmsman-contract: " << e.what() << "\n";
    return 2;
  }
  return cli::kExitUsage;
}
