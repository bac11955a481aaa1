// Reading the harness's JSON documents (truth.json, results.json, a capture's head report):
// parse without letting nlohmann's exceptions out (a number too large for a double is an
// out_of_range, not a parse_error), and check the "format" and "version" fields by type before
// comparing them, since json::value() throws when a field holds another type.
#ifndef INGRESS_MODELS_JSON_DOCUMENT_H_
#define INGRESS_MODELS_JSON_DOCUMENT_H_

#include <nlohmann/json.hpp>
#include <string>

#include "core/result.h"

namespace ingress::models {

// The document in `text`, or "not valid JSON: <where and why>" at `source`.
inline Result<nlohmann::json> ParseJson(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    return Error{source, std::string("not valid JSON: ") + e.what()};
  }
}

// OK when `doc` is an object whose "format" is `format` and whose "version" is `version`;
// `what` names the kind of file in the error ("truth file").
inline Status CheckFormat(const nlohmann::json& doc, const std::string& source,
                          const std::string& format, int version, const std::string& what) {
  const auto format_field = doc.is_object() ? doc.find("format") : doc.end();
  if (!doc.is_object() || format_field == doc.end() || !format_field->is_string() ||
      format_field->get<std::string>() != format) {
    return Error{source, "not an ingress " + what + " (no \"format\": \"" + format + "\")"};
  }
  const auto version_field = doc.find("version");
  if (version_field == doc.end() || !version_field->is_number_integer() ||
      version_field->get<long long>() != version) {
    return Error{source, what + " version " +
                             (version_field == doc.end() ? "missing" : version_field->dump()) +
                             " is not " + std::to_string(version)};
  }
  return OkStatus();
}

}  // namespace ingress::models

#endif  // INGRESS_MODELS_JSON_DOCUMENT_H_
