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

/// {"kind", "components", "text", "latex"} of one answer.
nlohmann::ordered_json value_json(const Value& v);

/// The answer of an exercise as the key has it: {"answer": …} or {"parts": {…}}.
void add_answers_json(const Solution& s, nlohmann::ordered_json& into);

}  // namespace hamilton
