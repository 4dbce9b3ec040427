#pragma once

#include <functional>
#include <string>

namespace lightlab::gl {

/// Routes KHR_debug messages (core in GL 4.3, an extension on 3.3) to `sink`
/// when the context offers them. Returns false when it does not.
/// Test builds make any error or high-severity message fail the test.
bool enableDebugOutput(std::function<void(bool isError, const std::string& message)> sink);

/// Number of error / high-severity messages seen since enableDebugOutput.
int debugErrorCount();

}  // namespace lightlab::gl
