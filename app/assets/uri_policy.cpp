#include "assets/uri_policy.hpp"

#include <algorithm>
#include <cctype>

namespace lightlab::assets {

namespace {

int base64Value(char c) {
  if (c >= 'A' && c <= 'Z')
    return c - 'A';
  if (c >= 'a' && c <= 'z')
    return c - 'a' + 26;
  if (c >= '0' && c <= '9')
    return c - '0' + 52;
  if (c == '+')
    return 62;
  if (c == '/')
    return 63;
  return -1;
}

int hexValue(char c) {
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  return -1;
}

void setError(std::string* error, std::string message) {
  if (error) {
    *error = std::move(message);
  }
}

}  // namespace

bool isDataUri(std::string_view uri) {
  return uri.substr(0, std::min<std::size_t>(uri.size(), 5)) == "data:";
}

std::optional<DataUri> parseDataUri(std::string_view uri, std::string* error) {
  if (!isDataUri(uri)) {
    setError(error, "not a data URI");
    return std::nullopt;
  }
  const std::size_t comma = uri.find(',');
  if (comma == std::string_view::npos) {
    setError(error, "data URI has no ',' before its payload");
    return std::nullopt;
  }
  const std::string_view header = uri.substr(5, comma - 5);
  constexpr std::string_view kBase64 = ";base64";
  if (header.size() < kBase64.size() || header.substr(header.size() - kBase64.size()) != kBase64) {
    setError(error, "data URI is not base64 (expected data:<type>;base64,...)");
    return std::nullopt;
  }
  const std::string_view mime = header.substr(0, header.size() - kBase64.size());
  if (mime.find(';') != std::string_view::npos) {
    setError(error, "data URI header '" + std::string(header) + "' is malformed");
    return std::nullopt;
  }
  DataUri result;
  result.mimeType = std::string(mime);
  result.payload = uri.substr(comma + 1);
  std::string why;
  if (!base64DecodedSize(result.payload, &why)) {
    setError(error, "data URI payload: " + why);
    return std::nullopt;
  }
  return result;
}

std::optional<std::uint64_t> base64DecodedSize(std::string_view payload, std::string* error) {
  std::size_t n = payload.size();
  std::size_t padding = 0;
  while (n > 0 && payload[n - 1] == '=' && padding < 2) {
    --n;
    ++padding;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (base64Value(payload[i]) < 0) {
      setError(error, "character " + std::to_string(i) + " is not base64");
      return std::nullopt;
    }
  }
  if (padding > 0 && payload.size() % 4 != 0) {
    setError(error, "base64 padding is wrong (length " + std::to_string(payload.size()) + ")");
    return std::nullopt;
  }
  if (n % 4 == 1) {
    setError(error, "base64 text is truncated (length " + std::to_string(payload.size()) + ")");
    return std::nullopt;
  }
  return static_cast<std::uint64_t>(n / 4 * 3 + (n % 4 == 0 ? 0 : n % 4 - 1));
}

std::optional<std::vector<std::uint8_t>> decodeBase64(std::string_view payload, std::string* error) {
  const auto size = base64DecodedSize(payload, error);
  if (!size) {
    return std::nullopt;
  }
  std::vector<std::uint8_t> out;
  out.reserve(static_cast<std::size_t>(*size));
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : payload) {
    if (c == '=') {
      break;
    }
    bits = (bits << 6) | static_cast<std::uint32_t>(base64Value(c));
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<std::uint8_t>((bits >> count) & 0xFFu));
    }
  }
  return out;
}

std::optional<std::string> percentDecode(std::string_view uri, std::string* error) {
  std::string out;
  out.reserve(uri.size());
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') {
      out += uri[i];
      continue;
    }
    if (i + 2 >= uri.size() || hexValue(uri[i + 1]) < 0 || hexValue(uri[i + 2]) < 0) {
      setError(error, "malformed percent escape at character " + std::to_string(i));
      return std::nullopt;
    }
    const char c = static_cast<char>(hexValue(uri[i + 1]) * 16 + hexValue(uri[i + 2]));
    if (c == '\0') {
      setError(error, "encoded NUL at character " + std::to_string(i));
      return std::nullopt;
    }
    out += c;
    i += 2;
  }
  return out;
}

std::optional<std::string> relativePathFromUri(std::string_view uri, std::string* error) {
  if (uri.empty()) {
    setError(error, "empty URI");
    return std::nullopt;
  }
  // A scheme is letters, digits, '+', '-', '.' before the first ':' (RFC 3986).
  // Any scheme is refused: file:, http:, a Windows drive letter "C:" alike.
  const std::size_t colon = uri.find(':');
  if (colon != std::string_view::npos) {
    const std::size_t slash = uri.find('/');
    if (slash == std::string_view::npos || colon < slash) {
      setError(error, "URI '" + std::string(uri) + "' has a scheme or drive; only relative paths are allowed");
      return std::nullopt;
    }
  }
  std::string why;
  auto decoded = percentDecode(uri, &why);
  if (!decoded) {
    setError(error, "URI '" + std::string(uri) + "': " + why);
    return std::nullopt;
  }
  const std::string& path = *decoded;
  if (path.find('\\') != std::string::npos) {
    setError(error, "URI '" + std::string(uri) + "' contains a backslash");
    return std::nullopt;
  }
  if (path.front() == '/') {
    setError(error,
             "URI '" + std::string(uri) + "' is an absolute path; only paths inside the model's folder are allowed");
    return std::nullopt;
  }
  if (path.find(':') != std::string::npos) {
    setError(error, "URI '" + std::string(uri) + "' contains ':' after decoding");
    return std::nullopt;
  }
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find('/', start);
    if (end == std::string::npos) {
      end = path.size();
    }
    const std::string_view segment(path.data() + start, end - start);
    if (segment == "..") {
      setError(error, "URI '" + std::string(uri) + "' leaves the model's folder ('..')");
      return std::nullopt;
    }
    start = end + 1;
  }
  if (path.back() == '/') {
    setError(error, "URI '" + std::string(uri) + "' names a folder");
    return std::nullopt;
  }
  return path;
}

}  // namespace lightlab::assets
