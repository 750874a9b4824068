// DDS-Security as a ROS 2 Jazzy process sets it up (SROS2): the environment read as rcl reads
// it (rcl/src/rcl/security.c), the enclave's files found as rmw_dds_common finds them
// (get_security_files), and the participant's properties filled as rmw_fastrtps Jazzy fills
// them (rmw_fastrtps_shared_cpp/src/participant.cpp), so that our participants and Jazzy's
// authenticate each other from the same keystore.
#pragma once

#include <fastdds/rtps/attributes/PropertyPolicy.h>

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace orchard_nav::ros {

/// A node that must not start: Enforce strategy without usable credentials.
class SecurityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What the environment asks for.
struct SecuritySettings {
  bool enabled = false;  ///< `ROS_SECURITY_ENABLE` is exactly "true"
  bool enforce = false;  ///< `ROS_SECURITY_STRATEGY` is exactly "Enforce" (else Permissive)
  std::string keystore;  ///< `ROS_SECURITY_KEYSTORE` (empty: not set)
  /// The enclave used: `ROS_SECURITY_ENCLAVE_OVERRIDE` if set, else `--enclave`, else "/".
  std::string enclave = "/";
};

/// Reads the settings. `getenv` is injectable for tests; `enclave_argument` is the
/// `--ros-args --enclave` value (empty: not given).
SecuritySettings readSecuritySettings(
    const std::string& enclave_argument, const std::function<const char*(const char*)>& getenv =
                                             [](const char* n) { return std::getenv(n); });

/// The enclave's directory as rcl finds it: KEYSTORE/enclaves for "/", else
/// KEYSTORE/enclaves/<enclave without its leading '/'>; nullopt if the keystore is unset or
/// that directory does not exist.
std::optional<std::string> secureRoot(const SecuritySettings& settings);

/// The six files of an enclave as `file://` URIs, keyed as rmw_dds_common keys them
/// (IDENTITY_CA, CERTIFICATE, PRIVATE_KEY, PERMISSIONS_CA, GOVERNANCE, PERMISSIONS, and CRL when
/// crl.pem exists); nullopt when any required one is not a regular file (symlinks followed).
/// PKCS#11 URIs (`*.p11`) are not supported: Debian's Fast DDS 2.9.1 has no PKCS#11 provider.
std::optional<std::map<std::string, std::string>> securityFiles(const std::string& secure_root);

/// The participant properties for an enclave's files: the builtin PKI-DH, Access-Permissions
/// and AES-GCM-GMAC plugins, and the security log (`ROS_SECURITY_LOG_FILE`,
/// `ROS_SECURITY_LOG_PUBLISH`, `ROS_SECURITY_LOG_VERBOSITY`) as rmw_fastrtps sets it.
/// @throws SecurityError for a log variable that is not valid.
eprosima::fastrtps::rtps::PropertyPolicy securityProperties(
    const std::map<std::string, std::string>& files,
    const std::function<const char*(const char*)>& getenv = [](const char* n) {
      return std::getenv(n);
    });

/// What a participant gets: properties to set (empty when unsecured) and, in Permissive mode
/// without credentials, the warning to log.
struct SecurityPlan {
  eprosima::fastrtps::rtps::PropertyPolicy properties;
  bool secured = false;
  std::string secure_root;
  std::string warning;
};

/// The whole decision of rcl + rmw_fastrtps for one participant.
/// @throws SecurityError in Enforce mode when the enclave directory or one of its files is
/// missing, naming what was looked for.
SecurityPlan planSecurity(
    const SecuritySettings& settings, const std::function<const char*(const char*)>& getenv =
                                          [](const char* n) { return std::getenv(n); });

}  // namespace orchard_nav::ros
