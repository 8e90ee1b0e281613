#include "security.hpp"

#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <fastdds/dds/log/Log.hpp>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace helmsman::bus {
namespace {

namespace dds = eprosima::fastdds::dds;

std::string readable_file(const std::filesystem::path& path) {
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(path, ec);
  if (ec || !std::filesystem::is_regular_file(absolute, ec)) {
    throw std::runtime_error("DDS Security: missing " + path.string() +
                             " (make the directory with ./helmsman security init DIR)");
  }
  if (!std::ifstream(absolute)) {
    throw std::runtime_error("DDS Security: cannot read " + path.string());
  }
  return absolute.string();
}

// Collects Fast DDS's error entries while a capture runs (Fast DDS has one global log with
// consumers that cannot be removed one by one, so this consumer stays and mostly idles).
class ErrorCapture final : public dds::LogConsumer {
 public:
  void Consume(const dds::Log::Entry& e) override {
    if (e.kind != dds::Log::Kind::Error) return;
    std::lock_guard lock(state().mutex);
    if (!state().active) return;
    if (!state().text.empty()) state().text += "; ";
    state().text += e.message;
  }
  struct State {
    std::mutex mutex;
    bool active = false;
    std::string text;
  };
  static State& state() {
    static State s;
    return s;
  }
};

// OpenSSL objects with their own deleters.
template <class T, void (*Free)(T*)>
struct Freer {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Freer<BIO, BIO_free_all>>;
using Cert = std::unique_ptr<X509, Freer<X509, X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Freer<EVP_PKEY, EVP_PKEY_free>>;
using Store = std::unique_ptr<X509_STORE, Freer<X509_STORE, X509_STORE_free>>;
using StoreCtx = std::unique_ptr<X509_STORE_CTX, Freer<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Freer<PKCS7, PKCS7_free>>;

Bio open_file(const std::string& path) { return Bio(BIO_new_file(path.c_str(), "r")); }

Cert read_cert(const std::string& path) {
  Bio b = open_file(path);
  return Cert(b ? PEM_read_bio_X509(b.get(), nullptr, nullptr, nullptr) : nullptr);
}

std::string openssl_error() {
  char buf[256] = "unknown OpenSSL error";
  if (const unsigned long e = ERR_get_error()) ERR_error_string_n(e, buf, sizeof buf);
  ERR_clear_error();
  return buf;
}

std::string subject_rfc2253(X509* cert) {
  Bio out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

Store store_of(X509* ca) {
  Store s(X509_STORE_new());
  X509_STORE_add_cert(s.get(), ca);
  return s;
}

// The identity: a certificate the identity CA signed, in date, with its private key.
std::string identity_problem(const SecurityFiles& f, std::string& subject) {
  Cert ca = read_cert(f.identity_ca), cert = read_cert(f.identity_certificate);
  if (!ca) return f.identity_ca + " is not a PEM certificate";
  if (!cert) return f.identity_certificate + " is not a PEM certificate";
  Store store = store_of(ca.get());
  StoreCtx ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
  if (X509_verify_cert(ctx.get()) != 1) {
    return f.identity_certificate + " does not verify against " + f.identity_ca + " (" +
           X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())) + ")";
  }
  Bio kb = open_file(f.private_key);
  Key key(kb ? PEM_read_bio_PrivateKey(kb.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!key || X509_check_private_key(cert.get(), key.get()) != 1) {
    return f.private_key + " is not the private key of " + f.identity_certificate;
  }
  subject = subject_rfc2253(cert.get());
  return "";
}

// A document S/MIME-signed by the permissions CA; `content` gets the signed text.
std::string signed_problem(const std::string& path, X509_STORE* store, std::string& content) {
  Bio in = open_file(path);
  BIO* signed_part = nullptr;
  Pkcs7 p7(in ? SMIME_read_PKCS7(in.get(), &signed_part) : nullptr);
  Bio detached(signed_part);
  if (!p7) return path + " is not an S/MIME document (" + openssl_error() + ")";
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store, detached.get(), out.get(), PKCS7_TEXT) != 1) {
    return path +
           ": its signature does not verify against the permissions CA (tampered, or "
           "signed by another CA: " +
           openssl_error() + ")";
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  content.assign(data, static_cast<std::size_t>(n));
  return "";
}

}  // namespace

std::string security_problem(const SecurityFiles& f) {
  std::string subject, governance, permissions;
  if (auto p = identity_problem(f, subject); !p.empty()) return p;
  Cert ca = read_cert(f.permissions_ca);
  if (!ca) return f.permissions_ca + " is not a PEM certificate";
  Store store = store_of(ca.get());
  if (auto p = signed_problem(f.governance, store.get(), governance); !p.empty()) return p;
  if (auto p = signed_problem(f.permissions, store.get(), permissions); !p.empty()) return p;
  if (permissions.find("<subject_name>" + subject + "</subject_name>") == std::string::npos) {
    return f.permissions + " has no grant for the certificate's subject " + subject;
  }
  return "";
}

SecurityFiles security_files(const std::string& dir, const std::string& role) {
  if (dir.empty()) throw std::runtime_error("DDS Security: dds.security.dir is not set");
  const std::filesystem::path root(dir), mine = root / "roles" / role;
  SecurityFiles f;
  f.identity_ca = readable_file(root / "identity_ca.cert.pem");
  f.identity_certificate = readable_file(mine / "cert.pem");
  f.private_key = readable_file(mine / "key.pem");
  f.permissions_ca = readable_file(root / "permissions_ca.cert.pem");
  f.governance = readable_file(root / "governance.p7s");
  f.permissions = readable_file(mine / "permissions.p7s");
  return f;
}

void add_security(const SecurityConfig& config, const std::string& role,
                  dds::DomainParticipantQos& pq) {
  const SecurityFiles f = security_files(config.dir, role);
  auto& p = pq.properties().properties();
  auto set = [&p](const std::string& name, const std::string& value) {
    p.emplace_back(name, value);
  };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", "file://" + f.identity_ca);
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", "file://" + f.identity_certificate);
  set("dds.sec.auth.builtin.PKI-DH.private_key", "file://" + f.private_key);
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", "file://" + f.permissions_ca);
  set("dds.sec.access.builtin.Access-Permissions.governance", "file://" + f.governance);
  set("dds.sec.access.builtin.Access-Permissions.permissions", "file://" + f.permissions);
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

std::string errors_logged_during(const std::function<void()>& create) {
  static std::once_flag registered;
  std::call_once(registered, [] { dds::Log::RegisterConsumer(std::make_unique<ErrorCapture>()); });
  auto& s = ErrorCapture::state();
  {
    std::lock_guard lock(s.mutex);
    s.active = true;
    s.text.clear();
  }
  create();
  dds::Log::Flush();
  std::lock_guard lock(s.mutex);
  s.active = false;
  return std::move(s.text);
}

}  // namespace helmsman::bus
