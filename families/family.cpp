// Family defaults and the registry of every family.
#include "families/family.h"

#include "common/error.h"
#include "families/expression/exercise.h"
#include "families/steps.h"

namespace hamilton {

std::vector<Misconception> Family::misconceptions(const Params&, const std::string&) const { return {}; }

std::vector<Accepted> Family::also_accepted(const Params&, const std::string&) const { return {}; }

std::optional<std::string> Family::accepts(const Params&, const std::string&, const Value&) const { return std::nullopt; }

Kind Family::part_kind(const std::string& part) const {
    for (const auto& p : parts())
        if (p.name == part) return p.kind;
    if (const ChainStep* step = steps().find(part)) return step->part.kind;
    throw LookupError(std::string(name()) + " has no part \"" + part + "\"");
}

// Defined with the families (families_*.cpp), in the contract's order.
void register_complex_families(std::vector<const Family*>& out);
void register_quaternion_families(std::vector<const Family*>& out);
void register_rotation_families(std::vector<const Family*>& out);
void register_orientation_families(std::vector<const Family*>& out);

const std::vector<const Family*>& all_families() {
    // never destroyed: the families live as long as the program (and LeakSanitizer agrees)
    static const std::vector<const Family*>& families = *[] {
        auto* out = new std::vector<const Family*>;
        register_complex_families(*out);
        register_quaternion_families(*out);
        register_rotation_families(*out);
        register_orientation_families(*out);
        return out;
    }();
    return families;
}

bool has_diagram(const Family& family) { return family.figure().kind != Figure::Kind::none; }

const Family* find_family(std::string_view name) {
    for (const Family* f : all_families())
        if (f->name() == name) return f;
    return nullptr;
}

const Family* find_family(std::string_view name, const std::string& definition) {
    if (definition.empty()) return find_family(name);
    return &expression::expression_family(definition);
}

const StepChain& Family::steps() const {
    static const StepChain none;
    return none;
}

const Figure& Family::figure() const {
    static const Figure none;
    return none;
}

}  // namespace hamilton
