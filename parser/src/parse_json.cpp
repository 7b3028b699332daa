#include <nlohmann/json.hpp>

#include "tokenizer.h"
#include "vh/parser/parser.h"

namespace vh::parser {

nlohmann::json to_json(const ParseResult& result, std::string_view input) {
  nlohmann::json pars = nlohmann::json::array();
  for (const par::Par& p : result.pars) pars.push_back(p);
  nlohmann::json diags = nlohmann::json::array();
  for (const Diagnostic& d : result.diagnostics) {
    diags.push_back({{"severity", to_string(d.severity)},
                     {"code", to_string(d.code)},
                     {"message", d.message},
                     {"span", nlohmann::json::array({d.begin, d.end})}});
  }
  // Bytes that are not UTF-8 would make the JSON unprintable.
  return nlohmann::json{{"input", valid_utf8(input)}, {"pars", std::move(pars)}, {"diagnostics", std::move(diags)}};
}

}  // namespace vh::parser
