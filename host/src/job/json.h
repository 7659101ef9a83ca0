// JSON text written by crackfx (`describe --json`, the demo's params.json) and the number
// form parameter values are printed in. Files are read with nlohmann::json (params_file.h).
#pragma once

#include <string>

namespace crackfx::job {

// Writes `text` as a JSON string literal, quotes included.
std::string jsonQuote(const std::string& text);
// Writes a double so that it reads back as the same double (shortest form that round-trips).
std::string jsonNumber(double value);

}  // namespace crackfx::job
