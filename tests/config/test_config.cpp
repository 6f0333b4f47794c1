// Configuration parsing (SPEC §9): defaults, --set overrides of every key, error messages that
// name the source, line, key and value, and the to_toml round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "config/config.hpp"
#include "config/config_error.hpp"
#include "config/config_loader.hpp"
#include "config/config_writer.hpp"

namespace tribosph::config {
namespace {

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

// ---------------------------------------------------------------------------------------------
// A generic view of a Config: every key as "section.key" -> value, through the same visit()
// the loader and writer use, so that a key added later is covered automatically.

using Value = std::variant<double, long, bool, std::string, std::array<double, 3>, AutoOrNumber,
                           model::MaterialChoice>;

enum class Kind { number, integer, vector3, boolean, choice, auto_or_number, material, text };

struct KeyInfo {
    Kind kind;
    Value value;
    Range range = Range::any_finite;
    long min = 0;
    std::vector<std::string> choices;
};

class Collector {
  public:
    Collector(std::map<std::string, KeyInfo>& out, std::string section)
        : out_(out), section_(std::move(section)) {}
    void number(const char* k, double v, Range r, const char*, const char*) {
        out_[name(k)] = {Kind::number, v, r, 0, {}};
    }
    void integer(const char* k, long v, long min, const char*, const char*) {
        out_[name(k)] = {Kind::integer, v, Range::any_finite, min, {}};
    }
    void vector3(const char* k, const std::array<double, 3>& v, Range r, const char*, const char*) {
        out_[name(k)] = {Kind::vector3, v, r, 0, {}};
    }
    void boolean(const char* k, bool v, const char*) { out_[name(k)] = {Kind::boolean, v}; }
    void choice(const char* k, const std::string& v, std::initializer_list<const char*> allowed,
                const char*) {
        out_[name(k)] = {Kind::choice, v, Range::any_finite, 0, {allowed.begin(), allowed.end()}};
    }
    void auto_or_number(const char* k, const AutoOrNumber& v, const char*, const char*) {
        out_[name(k)] = {Kind::auto_or_number, v};
    }
    void material(const char* k, const model::MaterialChoice& v, const char*) {
        out_[name(k)] = {Kind::material, v};
    }
    void text(const char* k, const std::string& v, const char*) { out_[name(k)] = {Kind::text, v}; }

  private:
    std::string name(const char* k) const { return section_ + "." + k; }
    std::map<std::string, KeyInfo>& out_;
    std::string section_;
};

std::map<std::string, KeyInfo> keys_of(const Config& config) {
    std::map<std::string, KeyInfo> out;
    Config copy = config;
    copy.visit_sections([&](const char* name, auto& params) {
        Collector c(out, name);
        params.visit(c);
    });
    return out;
}

/// Values equal: doubles within 4 ULP-ish (1e-15 relative), everything else exactly.
::testing::AssertionResult SameValue(const std::string& key, const Value& a, const Value& b) {
    auto close = [](double x, double y) {
        return std::abs(x - y) <= 1e-15 * std::max(std::abs(x), std::abs(y));
    };
    bool same = a.index() == b.index();
    if (same) {
        if (const auto* x = std::get_if<double>(&a))
            same = close(*x, std::get<double>(b));
        else if (const auto* v = std::get_if<std::array<double, 3>>(&a)) {
            const auto& w = std::get<std::array<double, 3>>(b);
            for (int k = 0; k < 3; ++k) same = same && close((*v)[k], w[k]);
        } else if (const auto* o = std::get_if<AutoOrNumber>(&a)) {
            const auto& p = std::get<AutoOrNumber>(b);
            same = o->has_value() == p.has_value() && (!o->has_value() || close(**o, *p));
        } else {
            same = a == b;
        }
    }
    if (same) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << key << " differs";
}

void expect_same_config(const Config& a, const Config& b) {
    const auto ka = keys_of(a), kb = keys_of(b);
    ASSERT_EQ(ka.size(), kb.size());
    for (const auto& [key, info] : ka) EXPECT_TRUE(SameValue(key, info.value, kb.at(key).value));
}

/// The ConfigError message of parse_config(text, source, overrides) ("" if it does not throw).
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {},
                     const std::string& source = "case.toml") {
    try {
        parse_config(text, source, overrides);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

// ---------------------------------------------------------------------------------------------

TEST(ConfigDefaults, EqualSpecValues) {
    const Config c = parse_config("", "empty.toml", {});
    EXPECT_DOUBLE_EQ(c.material.shear_modulus_GPa, 52.5);
    EXPECT_DOUBLE_EQ(c.material.density_g_cm3, 7.86);
    EXPECT_DOUBLE_EQ(c.material.a_bcc_angstrom, 2.85);
    EXPECT_DOUBLE_EQ(c.material.atomic_mass_g_mol, 55.845);
    EXPECT_EQ(c.model.n_l, 3000);
    EXPECT_EQ(c.model.slider_um, (std::array<double, 3>{17.10, 17.10, 8.55}));
    EXPECT_EQ(c.model.substrate_um, (std::array<double, 3>{51.30, 17.10, 8.55}));
    EXPECT_DOUBLE_EQ(c.model.slider_x_offset_um, 0.0);
    EXPECT_EQ(c.model.fixed_substrate_layers, 2);
    EXPECT_DOUBLE_EQ(c.sph.eta, 1.2);
    EXPECT_DOUBLE_EQ(c.sph.cutoff_h, 3.0);
    EXPECT_DOUBLE_EQ(c.sph.av_A, 0.1);
    EXPECT_DOUBLE_EQ(c.sph.av_B, 0.1);
    EXPECT_DOUBLE_EQ(c.sph.av_eps, 0.01);
    EXPECT_DOUBLE_EQ(c.sph.h_cr, 1.4);
    EXPECT_DOUBLE_EQ(c.sph.u0_J_kg, 0.0);
    EXPECT_EQ(c.sph.eos, "ideal_gas");
    EXPECT_DOUBLE_EQ(c.sph.bulk_modulus_GPa, 170.0);
    EXPECT_EQ(c.sph.continuity_form, "standard");
    EXPECT_EQ(c.sph.viscosity_form, "standard");
    EXPECT_DOUBLE_EQ(c.drive.velocity_m_s, 100.0);
    EXPECT_DOUBLE_EQ(c.drive.K_N_m, 0.051);
    EXPECT_DOUBLE_EQ(c.drive.gamma_dis_per_s, 1000.0);
    EXPECT_EQ(c.drive.slider_initial_velocity, "drive");
    EXPECT_DOUBLE_EQ(c.interface.kx_over_K, 0.2);
    EXPECT_DOUBLE_EQ(c.interface.ky_over_kx, 0.1);
    EXPECT_DOUBLE_EQ(c.interface.kz_over_kx, 0.1);
    EXPECT_EQ(c.interface.cutoff, "h");
    EXPECT_DOUBLE_EQ(c.load.normal_load_uN, 0.1);
    EXPECT_EQ(c.load.apply_to, "slider");
    EXPECT_FALSE(c.run.dt_ps.has_value());  // "auto"
    EXPECT_EQ(c.run.integrator, "staggered");
    EXPECT_DOUBLE_EQ(c.run.courant, 0.7);
    EXPECT_DOUBLE_EQ(c.run.courant_warn, 1.0);
    EXPECT_DOUBLE_EQ(c.run.sliding_um, 8.55);
    EXPECT_EQ(c.run.steps, 0);
    EXPECT_EQ(c.run.output_every, 1);
}

TEST(ConfigDefaults, SpecExampleFileEqualsDefaults) {
    // The TOML block of SPEC §9, verbatim.
    const char* spec = R"([material]
shear_modulus_GPa = 52.5
density_g_cm3     = 7.86
a_bcc_angstrom    = 2.85
atomic_mass_g_mol = 55.845

[model]
n_l                    = 3000
slider_um              = [17.10, 17.10, 8.55]
substrate_um           = [51.30, 17.10, 8.55]
slider_x_offset_um     = 0.0
fixed_substrate_layers = 2

[sph]
eta       = 1.2
cutoff_h  = 3.0          # kernel truncation radius in units of h
av_A      = 0.1
av_B      = 0.1
av_eps    = 0.01
h_cr      = 1.4
u0_J_kg   = 0.0
eos       = "ideal_gas"             # "ideal_gas" (paper) or "linear" (bulk modulus, beyond the paper)
bulk_modulus_GPa = 170.0            # used by eos = "linear"
continuity_form  = "standard"       # "standard" or "as_printed" (eq. 1 sign)
viscosity_form   = "standard"       # "standard" or "as_printed" (sign of Pi in eqs. 2-3)

[drive]
velocity_m_s            = 100.0
K_N_m                   = 0.051
gamma_dis_per_s         = 1000.0
slider_initial_velocity = "drive"   # "drive" (V) or "rest"

[interface]
kx_over_K  = 0.2
ky_over_kx = 0.1
kz_over_kx = 0.1
cutoff     = "h"                    # "h" (pair smoothing length) or "a_cg"

[load]
normal_load_uN = 0.1
apply_to       = "slider"           # "slider" (all particles) or "slider_top_layer"

[run]
dt_ps        = "auto"               # or a number, e.g. the paper's 285.0
courant      = 0.7                  # used by "auto" (SPEC: 0.1 on the shear wave, kdk scheme)
courant_warn = 1.0                  # a numeric dt above this Courant number is warned about
sliding_um   = 8.55                 # drive travel V*t; the run length (10 a_CG at N_l = 3000)
steps        = 0                    # if > 0, overrides sliding_um
output_every = 1                    # time-series row every this many steps
)";
    expect_same_config(parse_config(spec, "spec.toml", {}), Config{});
}

/// A double as TOML float text that reads back exactly.
std::string fmt_double(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    std::string s = buf;
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
}

/// A value different from `info`'s current one that is valid for the key, as TOML text, and
/// the value it should parse to. Geometry keys get values that keep the lattice whole.
std::pair<std::string, Value> other_value(const std::string& key, const KeyInfo& info) {
    if (key == "model.n_l") return {"1000", 1000L};
    if (key == "model.slider_um")
        return {"[8.55, 17.10, 8.55]", std::array<double, 3>{8.55, 17.10, 8.55}};
    if (key == "model.substrate_um")
        return {"[51.30, 34.20, 4.275]", std::array<double, 3>{51.30, 34.20, 4.275}};
    if (key == "material.a_bcc_angstrom") return {"5.7", 5.7};  // a_CG = 1.71 µm still fits
    if (key == "model.slider_x_offset_um") return {"1.71", 1.71};
    // A shape whose relief (the default amplitude's 1 um) leaves every column whole layers.
    if (key == "slider.shape" || key == "substrate.shape")
        return {"\"sinusoid\"", std::string("sinusoid")};
    switch (info.kind) {
        case Kind::number: {
            const double v = std::get<double>(info.value) * 2.0 + 0.375;
            return {fmt_double(v), v};
        }
        case Kind::integer: {
            const long v = std::get<long>(info.value) + 3;
            return {std::to_string(v), v};
        }
        case Kind::boolean: {
            const bool v = !std::get<bool>(info.value);
            return {v ? "true" : "false", v};
        }
        case Kind::choice:
            for (const auto& c : info.choices)
                if (c != std::get<std::string>(info.value)) return {"\"" + c + "\"", c};
            break;
        case Kind::auto_or_number:
            return {"123.5", AutoOrNumber(123.5)};
        case Kind::material: {
            // A material of one's own whose lattice constant (the paper's) keeps the sizes whole.
            const model::Material own{model::CubicLattice::bcc, 2.85, 63.546, 8.96, 48.0, 140.0};
            return {model::material_toml(own), model::MaterialChoice{"", own}};
        }
        case Kind::text:
            return {"\"map.csv\"", std::string("map.csv")};
        case Kind::vector3: {
            auto v = std::get<std::array<double, 3>>(info.value);
            for (double& c : v) c = 2.0 * c + 1.0;
            return {
                "[" + fmt_double(v[0]) + ", " + fmt_double(v[1]) + ", " + fmt_double(v[2]) + "]",
                v};
        }
    }
    ADD_FAILURE() << "no other value for " << key;
    return {"", 0.0};
}

TEST(ConfigOverride, EveryKeyIsOverridable) {
    const auto defaults = keys_of(Config{});
    ASSERT_GE(defaults.size(), 36u);  // the 36 SPEC §9 keys at least
    for (const auto& [key, info] : defaults) {
        SCOPED_TRACE(key);
        const auto [text, expected] = other_value(key, info);
        Config c;
        try {
            c = parse_config("", "empty.toml", {key + "=" + text});
        } catch (const ConfigError& e) {
            ADD_FAILURE() << "--set " << key << "=" << text << " rejected: " << e.what();
            continue;
        }
        const auto got = keys_of(c);
        for (const auto& [other, other_info] : got) {
            if (other == key) {
                EXPECT_TRUE(SameValue(key, other_info.value, expected));
                EXPECT_FALSE(SameValue(key, other_info.value, info.value)) << "unchanged";
            } else {
                EXPECT_TRUE(SameValue(other, other_info.value, defaults.at(other).value))
                    << "--set " << key << " also changed " << other;
            }
        }
    }
}

TEST(ConfigOverride, SetWinsOverFileAndIsValidated) {
    const Config c =
        parse_config("[sph]\neta = 1.5\n", "f.toml", {"sph.eta=1.3", "run.dt_ps=285.0"});
    EXPECT_DOUBLE_EQ(c.sph.eta, 1.3);
    ASSERT_TRUE(c.run.dt_ps.has_value());
    EXPECT_DOUBLE_EQ(*c.run.dt_ps, 285.0);
    // Later --set of the same key wins.
    EXPECT_DOUBLE_EQ(parse_config("", "f.toml", {"sph.eta=1.3", "sph.eta=1.4"}).sph.eta, 1.4);
    // Errors in a --set name the --set argument as the source.
    const std::string msg = error_of("", {"sph.etaa=1.3"});
    EXPECT_TRUE(Contains(msg, "--set sph.etaa=1.3"));
    EXPECT_TRUE(Contains(msg, "sph.eta'"));
    const std::string neg = error_of("", {"sph.eta=-1"});
    EXPECT_TRUE(Contains(neg, "--set sph.eta=-1"));
    EXPECT_TRUE(Contains(neg, "sph.eta"));
    EXPECT_TRUE(Contains(neg, "-1"));
    EXPECT_FALSE(error_of("", {"no_dot=1"}).empty());
    EXPECT_FALSE(error_of("", {"sph.eta"}).empty());
    EXPECT_FALSE(error_of("", {"sph.eta=not toml"}).empty());
}

// ---------------------------------------------------------------------------------------------
// Errors: the message names the source, the line, the key and the value.

struct ErrorCase {
    const char* what;
    const char* toml;
    std::vector<std::string> must_contain;
};

TEST(ConfigErrors, MessagesNameSourceLineKeyAndValue) {
    const ErrorCase cases[] = {
        {"unknown key",
         "[sph]\neta = 1.2\netaa = 1.3\n",
         {"case.toml", ":3", "sph.etaa", "1.3", "did you mean 'sph.eta'"}},
        {"unknown section",
         "[run]\nsteps = 3\n\n[sphh]\neta = 1.2\n",
         {"case.toml", ":4", "sphh", "'sph'"}},
        {"wrong type",
         "[material]\nshear_modulus_GPa = \"fifty\"\n",
         {"case.toml", ":2", "material.shear_modulus_GPa", "fifty", "number"}},
        {"zero shear modulus",
         "[material]\n\nshear_modulus_GPa = 0.0\n",
         {"case.toml", ":3", "material.shear_modulus_GPa", "0.0", "> 0"}},
        {"negative eta", "[sph]\neta = -1\n", {"case.toml", ":2", "sph.eta", "-1", "> 0"}},
        {"negative dt",
         "# comment\n[run]\ndt_ps = -5\n",
         {"case.toml", ":3", "run.dt_ps", "-5", "auto"}},
        {"zero dt", "[run]\ndt_ps = 0\n", {"case.toml", ":2", "run.dt_ps"}},
        {"n_l does not fit",
         "[model]\n# CG level\nn_l = 1600\n",
         {"case.toml", ":3", "model.n_l", "1600", "1500", "slider"}},
        {"malformed TOML", "[sph]\neta = 1.2\nav_A = = 0.1\n", {"case.toml", ":3"}},
        {"unclosed table header", "[sph\neta = 1.2\n", {"case.toml", ":1"}},
        {"non-integer for integer key",
         "[run]\nsteps = 2.5\n",
         {"case.toml", ":2", "run.steps", "2.5", "integer"}},
        {"integer below minimum",
         "[run]\noutput_every = 0\n",
         {"case.toml", ":2", "run.output_every", "0"}},
        {"unknown choice",
         "[sph]\neos = \"stiff\"\n",
         {"case.toml", ":2", "sph.eos", "stiff", "ideal_gas"}},
        {"vector of wrong length",
         "[model]\nslider_um = [17.1, 17.1]\n",
         {"case.toml", ":2", "model.slider_um"}},
        {"section is not a table", "sph = 3\n", {"case.toml", ":1", "sph"}},
        {"negative gamma",
         "[drive]\ngamma_dis_per_s = -1.0\n",
         {"case.toml", ":2", "drive.gamma_dis_per_s", "-1.0"}},
        {"nan", "[sph]\neta = nan\n", {"case.toml", ":2", "sph.eta", "nan"}},
    };
    for (const ErrorCase& c : cases) {
        SCOPED_TRACE(c.what);
        const std::string msg = error_of(c.toml);
        ASSERT_FALSE(msg.empty()) << "accepted:\n" << c.toml;
        for (const auto& part : c.must_contain) EXPECT_TRUE(Contains(msg, part));
    }
}

TEST(ConfigErrors, GeometryErrorNamesTheOffendingKey) {
    // The slider's x is not a whole number of bcc (or CG) cells: the message must name
    // model.slider_um and its line, not only model.n_l (which is not set here at all).
    const std::string msg = error_of("[model]\nslider_um = [17.0, 17.10, 8.55]\n");
    ASSERT_FALSE(msg.empty());
    EXPECT_TRUE(Contains(msg, "slider x"));
    EXPECT_TRUE(Contains(msg, "model.slider_um"));
    EXPECT_TRUE(Contains(msg, "case.toml:2"));
    // Same from a --set: the --set is the source.
    const std::string set =
        error_of("[model]\nn_l = 3000\n", {"model.slider_um=[17.0, 17.10, 8.55]"});
    EXPECT_TRUE(Contains(set, "--set model.slider_um="));
}

TEST(ConfigErrors, KernelCutoffAbove26IsRefusedWithItsLine) {
    // The pair loop's exponential holds for q² ≤ 708: κ is bounded (26² = 676).
    const std::string msg = error_of("[sph]\ncutoff_h = 27.0\n");
    EXPECT_TRUE(Contains(msg, "case.toml:2")) << msg;
    EXPECT_TRUE(Contains(msg, "sph.cutoff_h = 27")) << msg;
    EXPECT_TRUE(Contains(msg, "at most 26")) << msg;
    EXPECT_TRUE(Contains(error_of("", {"sph.cutoff_h=30"}), "at most 26"));
    EXPECT_EQ(error_of("[sph]\ncutoff_h = 26.0\n"), "");
}

TEST(ConfigErrors, SetOfUnknownSectionNamesTheSet) {
    const std::string msg = error_of("[sph]\neta = 1.2\n", {"foo.bar=1"});
    ASSERT_FALSE(msg.empty());
    EXPECT_TRUE(Contains(msg, "'foo'"));
    EXPECT_TRUE(Contains(msg, "--set foo.bar=1"));
}

TEST(ConfigErrors, UnknownKeySuggestsNearest) {
    EXPECT_TRUE(Contains(error_of("[run]\ncourrant = 0.2\n"), "run.courant'"));
    EXPECT_TRUE(Contains(error_of("[drive]\nK_N_M = 0.2\n"), "drive.K_N_m'"));
    EXPECT_TRUE(Contains(error_of("[matrial]\nshear_modulus_GPa = 1.0\n"), "'material'"));
}

TEST(ConfigErrors, ArraysAndTablesInMessagesStayOnOneLine) {
    // Found by scripts/fuzz-config.sh: toml++ formatted [inf] with undefined behaviour.
    EXPECT_TRUE(
        Contains(error_of("[load]\nV0 = [ inf, nan, 1.5 ]\n"), "'load.V0' = [inf, nan, 1.5]"));
    EXPECT_TRUE(Contains(error_of("[load]\nV0 = { a = [1, 2], b = 'x' }\n"),
                         "'load.V0' = { a = [1, 2], b = 'x' }"));
}

TEST(ConfigErrors, LoadConfigMissingFile) {
    try {
        load_config("/nonexistent/dir/none.toml", {});
        FAIL() << "a missing file was accepted";
    } catch (const ConfigError& e) {
        EXPECT_TRUE(Contains(e.what(), "/nonexistent/dir/none.toml"));
    }
}

TEST(ConfigErrors, ValidNonDefaultGeometryAccepted) {
    // N_l = 2000 fits every dimension (30 x 30 x 15 slider).
    EXPECT_EQ(parse_config("[model]\nn_l = 2000\n", "ok.toml", {}).model.n_l, 2000);
    EXPECT_EQ(error_of("[model]\nn_l = 2000\n"), "");
    // An integer for a number key is fine.
    EXPECT_DOUBLE_EQ(parse_config("[sph]\neta = 2\n", "ok.toml", {}).sph.eta, 2.0);
}

TEST(ConfigErrors, IntegersBeyondDoublePrecisionAreNumbers) {
    // Found by scripts/fuzz-config.sh: toml++ gives no double for integers above 2^53, which
    // once escaped as std::bad_optional_access. They are numbers like any other.
    EXPECT_DOUBLE_EQ(
        parse_config("[sph]\nu0_J_kg = -9223372036854775808\n", "big.toml", {}).sph.u0_J_kg,
        -9223372036854775808.0);
    EXPECT_DOUBLE_EQ(*parse_config("[run]\ndt_ps = 9007199254740993\n", "big.toml", {}).run.dt_ps,
                     9007199254740992.0);
    EXPECT_TRUE(Contains(error_of("[model]\nslider_um = [17.1, 9223372036854775807, 8.55]\n"),
                         "model.slider_um"));
    EXPECT_TRUE(Contains(error_of("[sph]\neta = -9223372036854775808\n"), "sph.eta"));
}

// ---------------------------------------------------------------------------------------------

TEST(ConfigRoundTrip, ToTomlReparsesToSameValues) {
    const Config c = parse_config(R"(
[material]
shear_modulus_GPa = 81.6
[model]
n_l = 1000
slider_x_offset_um = 0.57
[sph]
eta = 1.3
eos = "linear"
viscosity_form = "as_printed"
[drive]
K_N_m = 0.0510000000000001
slider_initial_velocity = "rest"
[interface]
kx_over_K = 0.1
kz_over_kx = 0.6
cutoff = "a_cg"
[load]
normal_load_uN = 0.35
apply_to = "slider_top_layer"
[run]
dt_ps = 12.345678901234567
steps = 77
output_every = 5
)",
                                  "several.toml", {});
    ASSERT_EQ(c.model.n_l, 1000);
    const std::string text = to_toml(c);
    const Config back = parse_config(text, "roundtrip.toml", {});
    expect_same_config(back, c);
    // And the round trip is not vacuous: the non-default values survived.
    EXPECT_EQ(back.sph.eos, "linear");
    EXPECT_EQ(back.run.steps, 77);
    ASSERT_TRUE(back.run.dt_ps.has_value());
    EXPECT_DOUBLE_EQ(*back.run.dt_ps, 12.345678901234567);
    EXPECT_DOUBLE_EQ(back.drive.K_N_m, 0.0510000000000001);
    // Defaults round-trip too (dt_ps = "auto").
    expect_same_config(parse_config(to_toml(Config{}), "defaults.toml", {}), Config{});
    // Every key is written.
    for (const auto& [key, info] : keys_of(c)) {
        const std::string k = key.substr(key.find('.') + 1);
        EXPECT_TRUE(Contains(text, "\n" + k + " ")) << key;
    }
}

}  // namespace
}  // namespace tribosph::config
