#pragma once
// The page's own files (app/web/), embedded at build time by vh_embed.
#include <optional>
#include <string_view>
#include <vector>

namespace vh::app::web {

std::optional<std::string_view> embedded_file(std::string_view name);
std::vector<std::string_view> names();

}  // namespace vh::app::web
