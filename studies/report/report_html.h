#pragma once
// The pieces a report.html is written with: escaping, embedding files, numbers for reading.

#include <nlohmann/json.hpp>
#include <string>

namespace dhsim::studies {

/// `text` with &, <, >, " and ' replaced by their character references.
std::string htmlEscape(const std::string& text);

/// RFC 4648 base64 of `bytes`, no line breaks.
std::string base64Encode(const std::string& bytes);

/// `json` as text that can stand inside <script type="application/json">: "</" is written "<\/".
std::string jsonForScript(const nlohmann::json& json);

/// `text` (a script or style) made safe to inline between <script> or <style> tags: every "</"
/// written "<\/", which JavaScript and CSS read as the same text in strings and comments.
std::string inlineSafe(const std::string& text);

/// `value` rounded for reading: 4 significant digits, integers in full up to 1e7, exponent form
/// below 1e-3 and from 1e7.
std::string numberForReading(double value);

/// The whole content of the file at `path`; throws std::runtime_error naming it when unreadable.
std::string readFileBytes(const std::string& path);

}  // namespace dhsim::studies
