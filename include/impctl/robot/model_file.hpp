#pragma once
// A robot's model file (a URDF, an MJCF and the files it includes) is untrusted input: it is read
// with a size bound and its bodies are counted before a parser sees it, so that no file (a
// chain of a million links, a nesting that would overflow a recursive parser, /dev/zero) makes
// a loader run for long, exhaust memory or crash. The adapters (impctl::kdl, impctl::mujoco)
// read through these; what a file says (masses, inertias, frames) is checked after parsing.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "impctl/param_error.hpp"

namespace impctl {

/// 16 MiB: the shipped Panda's URDF and MJCF are 6 and 5 KB (meshes are separate files)
inline constexpr std::size_t kMaxModelFileBytes = std::size_t{16} << 20;
/// <link> elements of a URDF, <body> elements of an MJCF with its includes: a serial arm has a
/// dozen; a scene with a robot, a table and its objects well under a thousand
inline constexpr int kMaxModelBodies = 1000;

/// The whole file, or nullopt after an error naming `field` and the path: not a regular file,
/// not readable, or larger than kMaxModelFileBytes (read no further than that).
std::optional<std::string> read_model_file(const std::string& path, const std::string& field, ParamErrors& errors);

/// How many elements `<tag ...>` the XML text has (`<tag` followed by a space, '>' or '/'),
/// comments and all: a bound before parsing, not a parse.
int count_xml_elements(std::string_view text, std::string_view tag);

}  // namespace impctl
