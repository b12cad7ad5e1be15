#pragma once
// Shared by the YAML loaders: reading scalars, describing nodes in one line, and applying
// "--set key=value" overrides to a parsed document.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "impctl/param_error.hpp"
#include "impctl/yaml/overrides.hpp"

namespace impctl::yaml::detail {

inline constexpr const char* kMissing = "(missing)";

/// A node in one line: a scalar as written, a mapping by its keys, a sequence by its items.
std::string describe(const YAML::Node& node);

/// A mapping key as text; empty when the key is not a scalar (YAML allows "? [a, b]: c").
inline std::string key_name(const YAML::Node& key) { return key.IsScalar() ? key.Scalar() : std::string(); }

inline constexpr const char* kNotAPlainKey = "must be a plain key name, not a sequence or a mapping";

/// A YAML or C++ number: "1e5", "-0.5", ".nan", ".inf", "nan", "inf".
bool scalar_to_double(const std::string& text, double& value);

/// "did you mean" text for an unknown key among `keys`; when the key holds a character that is
/// not printable ASCII (a Cyrillic letter, a non-breaking space: it looks like the key it is
/// not), the text names that character, its code point and its place.
std::string unknown_key_message(const std::string& key, const std::vector<std::string>& keys);

/// "must be valid YAML (line L, column C: ...)"
std::string syntax_error(const YAML::Exception& e);

/// A config is untrusted input: its text, its nesting and its size once its aliases are
/// expanded are bounded, so that no file (a YAML "billion laughs" of nested aliases, say) can
/// make a loader run for long or exhaust memory. Real configs have a few hundred nodes, four levels deep.
inline constexpr std::size_t kMaxConfigBytes = 1 << 20;  ///< 1 MiB of text
inline constexpr int kMaxConfigDepth = 32;               ///< nested sequences and mappings
inline constexpr long kMaxConfigNodes = 100000;          ///< nodes, each alias counted at every use

/// "" when `root` is within kMaxConfigDepth and kMaxConfigNodes (aliases expanded), else what
/// was exceeded. Stops counting at the limit: bounded time whatever the document.
std::string check_config_size(const YAML::Node& root);

/// The whole file, or nullopt after appending an error naming `field` and the path. A file
/// larger than kMaxConfigBytes is an error (read no further than that); so are a path that is
/// not a regular file or a pipe (a folder, /dev/null, a device) and a file that holds nothing
/// but blanks and comments: either would otherwise read as an empty document, and an empty
/// document is the built-in defaults, a run that looks like the user's and is not.
std::optional<std::string> read_text_file(const std::string& path, const std::string& field, ParamErrors& errors);

/// `text` as one YAML document (an empty text is a null node), or nullopt after appending an
/// error {field, value, why} (a duplicate key: {the key, `origin` and its lines, why}, in the
/// mappings reached through mappings from the root): a syntax error, a second document ("---"), a document over
/// the size limits, or a key given twice in one mapping (yaml-cpp keeps the first, so an edit
/// appended at the end of a file would be ignored).
std::optional<YAML::Node> load_document(const std::string& text, const std::string& field, const std::string& value,
                                        const std::string& origin, ParamErrors& errors);

/// Parses `text` (an empty document is an empty mapping) and applies `overrides`, each of whose
/// keys must be in `keys` (dotted section.name). Problems go to `errors`; the root is returned
/// even when there are some, so that the rest can still be checked.
/// Every section and key of `root` not among `all_keys` (section.key) is an error, with a "did
/// you mean"; a section that is not a mapping too.
void check_known_keys(const YAML::Node& root, const std::vector<std::string>& all_keys, ParamErrors& errors);

YAML::Node parse_with_overrides(const std::string& text, const std::string& origin,
                                const std::vector<Override>& overrides, const std::vector<std::string>& keys,
                                ParamErrors& errors, bool& parsed);

}  // namespace impctl::yaml::detail
