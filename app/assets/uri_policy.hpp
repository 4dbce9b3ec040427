#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::assets {

/// A `data:` URI split into its parts. Only base64 payloads are accepted.
struct DataUri {
  std::string mimeType;
  std::string_view payload;  ///< the base64 text after the comma
};

bool isDataUri(std::string_view uri);

/// Parses "data:<mime>;base64,<payload>". Returns an error message when the
/// header is malformed (e.g. "data:x;;base64,"), is not base64, or the payload
/// has characters outside the base64 alphabet or bad padding.
std::optional<DataUri> parseDataUri(std::string_view uri, std::string* error);

/// Number of bytes `payload` decodes to; nullopt (with a message naming the
/// offending character's position) when it is not valid base64.
std::optional<std::uint64_t> base64DecodedSize(std::string_view payload, std::string* error);

/// Strict base64 decoding (RFC 4648 alphabet, '=' padding optional at the end).
std::optional<std::vector<std::uint8_t>> decodeBase64(std::string_view payload, std::string* error);

/// Percent-decodes a URI reference ("%20" -> " "). A malformed escape or an
/// encoded NUL is an error.
std::optional<std::string> percentDecode(std::string_view uri, std::string* error);

/// Checks that a (non-data) URI names a file inside the model's folder:
/// no scheme (`file:`, `http:`, ...), no absolute path or drive letter, no
/// backslash, no `..` segment, no NUL. Returns the decoded relative path, or
/// nullopt with the reason in `error`. Nothing is read or touched on disk.
std::optional<std::string> relativePathFromUri(std::string_view uri, std::string* error);

}  // namespace lightlab::assets
