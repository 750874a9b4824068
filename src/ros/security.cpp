#include "orchard_nav/ros/security.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <utility>
#include <vector>

namespace orchard_nav::ros {
namespace {

namespace fs = std::filesystem;
using eprosima::fastrtps::rtps::PropertyPolicy;

std::string envOrEmpty(const std::function<const char*(const char*)>& getenv, const char* name) {
  const char* v = getenv(name);
  return v == nullptr ? std::string() : std::string(v);
}

// rcutils' severity names (case-insensitive) mapped as rmw_fastrtps maps them to the
// DDS-Security logging levels.
std::optional<std::string> securityLogLevel(std::string severity) {
  std::transform(severity.begin(), severity.end(), severity.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  static const std::vector<std::pair<std::string, std::string>> kLevels = {
      {"FATAL", "EMERGENCY_LEVEL"},
      {"ERROR", "ERROR_LEVEL"},
      {"WARN", "WARNING_LEVEL"},
      {"INFO", "INFORMATIONAL_LEVEL"},
      {"DEBUG", "DEBUG_LEVEL"}};
  for (const auto& [name, level] : kLevels) {
    if (name == severity) return level;
  }
  return std::nullopt;
}

}  // namespace

SecuritySettings readSecuritySettings(const std::string& enclave_argument,
                                      const std::function<const char*(const char*)>& getenv) {
  SecuritySettings s;
  s.enabled = envOrEmpty(getenv, "ROS_SECURITY_ENABLE") == "true";
  s.enforce = envOrEmpty(getenv, "ROS_SECURITY_STRATEGY") == "Enforce";
  s.keystore = envOrEmpty(getenv, "ROS_SECURITY_KEYSTORE");
  const std::string override_enclave = envOrEmpty(getenv, "ROS_SECURITY_ENCLAVE_OVERRIDE");
  if (!override_enclave.empty()) {
    s.enclave = override_enclave;
  } else if (!enclave_argument.empty()) {
    s.enclave = enclave_argument;
  }
  return s;
}

std::optional<std::string> secureRoot(const SecuritySettings& settings) {
  if (settings.keystore.empty()) return std::nullopt;
  fs::path root = fs::path(settings.keystore) / "enclaves";
  // rcl drops the first character of the enclave (its leading '/') and appends the rest.
  if (settings.enclave != "/") root /= settings.enclave.substr(1);
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return std::nullopt;
  return root.generic_string();
}

std::optional<std::map<std::string, std::string>> securityFiles(const std::string& secure_root) {
  static const std::vector<std::pair<std::string, std::string>> kRequired = {
      {"IDENTITY_CA", "identity_ca.cert.pem"},
      {"CERTIFICATE", "cert.pem"},
      {"PRIVATE_KEY", "key.pem"},
      {"PERMISSIONS_CA", "permissions_ca.cert.pem"},
      {"GOVERNANCE", "governance.p7s"},
      {"PERMISSIONS", "permissions.p7s"}};
  std::map<std::string, std::string> files;
  std::error_code ec;
  for (const auto& [key, name] : kRequired) {
    const fs::path path = fs::path(secure_root) / name;
    if (!fs::is_regular_file(path, ec)) return std::nullopt;
    files[key] = "file://" + path.generic_string();
  }
  const fs::path crl = fs::path(secure_root) / "crl.pem";
  if (fs::is_regular_file(crl, ec)) files["CRL"] = "file://" + crl.generic_string();
  return files;
}

PropertyPolicy securityProperties(const std::map<std::string, std::string>& files,
                                  const std::function<const char*(const char*)>& getenv) {
  PropertyPolicy policy;
  auto& p = policy.properties();
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", files.at("IDENTITY_CA"));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", files.at("CERTIFICATE"));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", files.at("PRIVATE_KEY"));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                 files.at("PERMISSIONS_CA"));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", files.at("GOVERNANCE"));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", files.at("PERMISSIONS"));
  if (files.count("CRL") > 0) {
    p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_crl", files.at("CRL"));
  }

  bool logging = false;
  const std::string log_file = envOrEmpty(getenv, "ROS_SECURITY_LOG_FILE");
  if (!log_file.empty()) {
    p.emplace_back("dds.sec.log.builtin.DDS_LogTopic.log_file", log_file);
    logging = true;
  }
  const std::string publish = envOrEmpty(getenv, "ROS_SECURITY_LOG_PUBLISH");
  if (!publish.empty()) {
    if (publish != "true" && publish != "false") {
      throw SecurityError("ROS_SECURITY_LOG_PUBLISH is not valid: '" + publish +
                          "' is not a supported value (use 'true' or 'false')");
    }
    p.emplace_back("dds.sec.log.builtin.DDS_LogTopic.distribute", publish);
    logging = true;
  }
  const std::string verbosity = envOrEmpty(getenv, "ROS_SECURITY_LOG_VERBOSITY");
  if (!verbosity.empty()) {
    const auto level = securityLogLevel(verbosity);
    if (!level) {
      throw SecurityError("ROS_SECURITY_LOG_VERBOSITY is not valid: " + verbosity +
                          " is not a supported verbosity (use DEBUG, INFO, WARN, ERROR or FATAL)");
    }
    p.emplace_back("dds.sec.log.builtin.DDS_LogTopic.logging_level", *level);
    logging = true;
  }
  if (logging) p.emplace_back("dds.sec.log.plugin", "builtin.DDS_LogTopic");
  return policy;
}

SecurityPlan planSecurity(const SecuritySettings& settings,
                          const std::function<const char*(const char*)>& getenv) {
  SecurityPlan plan;
  if (!settings.enabled) return plan;
  const auto root = secureRoot(settings);
  if (!root) {
    const std::string where =
        settings.keystore.empty()
            ? std::string("ROS_SECURITY_KEYSTORE is not set")
            : "no directory for enclave '" + settings.enclave + "' in keystore '" +
                  settings.keystore + "' (expected " + settings.keystore + "/enclaves" +
                  (settings.enclave == "/" ? std::string() : settings.enclave) + ")";
    if (settings.enforce) {
      throw SecurityError("SECURITY ERROR (ROS_SECURITY_STRATEGY=Enforce): " + where +
                          "; refusing to start without credentials");
    }
    plan.warning = "security enabled but " + where + ": running UNSECURED (Permissive)";
    return plan;
  }
  const auto files = securityFiles(*root);
  if (!files) {
    const std::string what = "enclave directory '" + *root +
                             "' lacks one of identity_ca.cert.pem, cert.pem, key.pem, "
                             "permissions_ca.cert.pem, governance.p7s, permissions.p7s";
    if (settings.enforce) {
      throw SecurityError("SECURITY ERROR (ROS_SECURITY_STRATEGY=Enforce): " + what +
                          "; refusing to start without credentials");
    }
    plan.warning = "security enabled but " + what + ": running UNSECURED (Permissive)";
    return plan;
  }
  plan.properties = securityProperties(*files, getenv);
  plan.secured = true;
  plan.secure_root = *root;
  return plan;
}

}  // namespace orchard_nav::ros
