// The same worked solution printed as plain text (terminal) and as JSON (contract).
#pragma once

#include "families/solution.h"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace hamilton {

/// The statement, every step with its lines, and the answer(s), for a terminal.
std::string render_text(const Solution& s);

/// CONTRACT.md's `hamilton solve --json` object: family, params, answer (or parts), steps.
nlohmann::ordered_json render_json(const Solution& s);


}  // namespace hamilton
