#include "options.h"

#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "bindings.h"
#include "hvsa/errors.h"
#include "hvsa/proxy.h"

namespace py = pybind11;

namespace hvsa::python {
namespace {

struct Keyword {
  const char* name;
  const char* help;
  std::function<py::object(const ApproximateCall&)> get;
  std::function<void(ApproximateCall&, py::handle)> set;
};

std::string py_type_name(py::handle value) { return py::str(py::type::of(value).attr("__name__")); }

// A number of the keyword's type; bool is no number here (k=True is a slip).
// One out of the C++ type's range is a UsageError (a ValueError).
template <class T>
T number(py::handle value, const char* name) {
  const bool is_number = !PyBool_Check(value.ptr()) &&
                         (std::is_floating_point_v<T> ? PyNumber_Check(value.ptr()) != 0
                                                      : PyIndex_Check(value.ptr()) != 0);
  if (!is_number)
    throw py::type_error(std::string("approximate(): ") + name + " must be " +
                         (std::is_floating_point_v<T> ? "a number" : "an integer") + " (got " +
                         py_type_name(value) + " " + py::repr(value).cast<std::string>() + ")");
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw UsageError(std::string(name) + ": " + py::repr(value).cast<std::string>() + " is out of range (" +
                     std::to_string(std::numeric_limits<T>::lowest()) + " .. " +
                     std::to_string(std::numeric_limits<T>::max()) + ")");
  }
}

std::string text(py::handle value, const char* name) {
  if (!py::isinstance<py::str>(value))
    throw py::type_error(std::string("approximate(): ") + name + " must be a str (got " + py_type_name(value) + ")");
  return value.cast<std::string>();
}

// One of `names` (the CLI's spellings), else UsageError listing them.
template <class Enum>
Enum choice(py::handle value, const char* name, const std::vector<std::pair<const char*, Enum>>& names) {
  const std::string given = text(value, name);
  std::string list;
  for (const auto& [n, e] : names) {
    if (given == n) return e;
    list += (list.empty() ? "" : ", ") + std::string(n);
  }
  throw UsageError(std::string(name) + ": '" + given + "' is not one of " + list);
}

template <class Enum>
py::object name_of(Enum e, const std::vector<std::pair<const char*, Enum>>& names) {
  for (const auto& [n, v] : names)
    if (v == e) return py::str(n);
  return py::none();
}

const std::vector<std::pair<const char*, Metric>> kMetrics{{"l21", Metric::L21}, {"l2", Metric::L2}};
const std::vector<std::pair<const char*, Seeding>> kSeedings{
    {"hierarchical", Seeding::Hierarchical}, {"farthest", Seeding::Farthest}, {"random", Seeding::Random}};

std::string default_primitives() {
  std::string list;
  for (ProxyType t : all_proxy_types())
    if (Primitives{}.allows(t)) list += (list.empty() ? "" : ",") + std::string(type_name(t));
  return list;
}

// A list of type names, or one comma-separated string of them (the CLI's form).
void set_primitives(ApproximateCall& call, py::handle value) {
  std::vector<std::string> names;
  if (py::isinstance<py::str>(value)) {
    call.primitives = value.cast<std::string>();
    std::stringstream list(call.primitives);
    for (std::string name; std::getline(list, name, ',');) names.push_back(name);
  } else {
    if (!py::isinstance<py::sequence>(value))
      throw py::type_error("approximate(): primitives must be a list of type names (got " + py_type_name(value) + ")");
    call.primitives.clear();
    for (py::handle item : value.cast<py::sequence>()) {
      names.push_back(text(item, "primitives"));
      call.primitives += (call.primitives.empty() ? "" : ",") + names.back();
    }
  }
  if (names.empty()) throw UsageError("primitives: empty list");
  call.options.primitives.types = 0;
  for (const std::string& name : names) {
    const auto type = proxy_type_named(name);
    if (!type) {
      std::string known;
      for (ProxyType t : all_proxy_types()) known += (known.empty() ? "" : ", ") + std::string(type_name(t));
      throw UsageError("primitives: unknown type '" + name + "' (expected " + known + ")");
    }
    call.options.primitives.allow(*type);
  }
}

py::object get_primitives(const ApproximateCall& call) {
  py::list names;
  for (ProxyType t : all_proxy_types())
    if (call.options.primitives.allows(t)) names.append(py::str(std::string(type_name(t))));
  return names;
}

// The table. The names are the library's (Options' fields), shortened where
// the CLI has a flag for it; max_iterations, like --max-iters, caps every phase.
const std::vector<Keyword>& keywords() {
  using C = ApproximateCall;
  static const std::vector<Keyword> table{
      {"k", "number of regions (proxies), 1 <= k <= #faces and at least the number of connected components",
       [](const C& c) { return py::int_(c.options.proxies); },
       [](C& c, py::handle v) { c.options.proxies = number<int>(v, "k"); }},
      {"metric", "'l21' (normal deviation) or 'l2' (squared distance)",
       [](const C& c) { return name_of(c.options.metric, kMetrics); },
       [](C& c, py::handle v) { c.options.metric = choice(v, "metric", kMetrics); }},
      {"primitives",
       "proxy types allowed after the planar phase: a list of 'plane', 'sphere', 'cylinder', 'cone', "
       "'torus', 'blend' (or one comma-separated str)",
       get_primitives, set_primitives},
      {"seeding", "'hierarchical', 'farthest' or 'random'",
       [](const C& c) { return name_of(c.options.seeding, kSeedings); },
       [](C& c, py::handle v) { c.options.seeding = choice(v, "seeding", kSeedings); }},
      {"seed", "seed of every random choice (same input, options and seed: same result)",
       [](const C& c) { return py::int_(c.options.seed); },
       [](C& c, py::handle v) { c.options.seed = number<std::uint64_t>(v, "seed"); }},
      {"max_iterations", "maximum Lloyd iterations per phase (every phase, as --max-iters)",
       [](const C& c) { return py::int_(c.options.planar.max_iterations); },
       [](C& c, py::handle v) {
         c.options.planar.max_iterations = c.options.hybrid.max_iterations = number<int>(v, "max_iterations");
       }},
      {"tolerance", "the planar phase stops when its lowest energy falls by at most this fraction",
       [](const C& c) { return py::float_(c.options.planar.tolerance); },
       [](C& c, py::handle v) { c.options.planar.tolerance = number<double>(v, "tolerance"); }},
      {"patience", "Lloyd steps without a new lowest energy before the planar phase stops",
       [](const C& c) { return py::int_(c.options.planar.patience); },
       [](C& c, py::handle v) { c.options.planar.patience = number<int>(v, "patience"); }},
      {"teleports", "teleport attempts per phase: 'all' (up to k) or a count (0: none)",
       [](const C& c) {
         return c.options.max_teleports ? py::object(py::int_(*c.options.max_teleports)) : py::object(py::str("all"));
       },
       [](C& c, py::handle v) {
         if (py::isinstance<py::str>(v)) {
           if (v.cast<std::string>() != "all")
             throw UsageError("teleports: expected 'all' or a count (got '" + v.cast<std::string>() + "')");
           c.options.max_teleports.reset();
         } else {
           c.options.max_teleports = number<int>(v, "teleports");
         }
       }},
      {"teleport_iterations", "Lloyd iterations run after a teleport before it is judged (planar phase)",
       [](const C& c) { return py::int_(c.options.planar.teleport_iterations); },
       [](C& c, py::handle v) { c.options.planar.teleport_iterations = number<int>(v, "teleport_iterations"); }},
      {"teleport_batch", "> 0: the first teleports go in batches of k / this (0: one at a time)",
       [](const C& c) { return py::int_(c.options.teleport_batch); },
       [](C& c, py::handle v) { c.options.teleport_batch = number<int>(v, "teleport_batch"); }},
      {"relaxations", "Lloyd iterations after each seeding round",
       [](const C& c) { return py::int_(c.options.relaxations); },
       [](C& c, py::handle v) { c.options.relaxations = number<int>(v, "relaxations"); }},
      {"hybrid_tolerance", "tolerance of the phases with spheres, cylinders, cones, tori and blends",
       [](const C& c) { return py::float_(c.options.hybrid.tolerance); },
       [](C& c, py::handle v) { c.options.hybrid.tolerance = number<double>(v, "hybrid_tolerance"); }},
      {"hybrid_patience", "patience of those phases",
       [](const C& c) { return py::int_(c.options.hybrid.patience); },
       [](C& c, py::handle v) { c.options.hybrid.patience = number<int>(v, "hybrid_patience"); }},
      {"hybrid_teleport_iterations", "teleport_iterations of those phases",
       [](const C& c) { return py::int_(c.options.hybrid.teleport_iterations); },
       [](C& c, py::handle v) {
         c.options.hybrid.teleport_iterations = number<int>(v, "hybrid_teleport_iterations");
       }},
      {"type_margin",
       "Occam's razor: a type that generalises a simpler one replaces it only when its energy is "
       "lower by this factor, (1 + margin) times",
       [](const C& c) { return py::float_(c.options.type_margin); },
       [](C& c, py::handle v) { c.options.type_margin = number<double>(v, "type_margin"); }},
      {"curvature_rings", "rings of faces over which the curvature tensor is averaged (cylinder axes)",
       [](const C& c) { return py::int_(c.options.curvature_rings); },
       [](C& c, py::handle v) { c.options.curvature_rings = number<int>(v, "curvature_rings"); }},
      {"max_radius_ratio",
       "a curved proxy whose radius exceeds this many times the RMS spread of its region's "
       "barycentres is rejected (a plane serves the region)",
       [](const C& c) { return py::float_(c.options.fit.max_radius_ratio); },
       [](C& c, py::handle v) { c.options.fit.max_radius_ratio = number<double>(v, "max_radius_ratio"); }},
      {"max_axis_spread",
       "curvature-axis spread (1 - lambda_max / trace) above which a region gets no curvature-axis cylinder",
       [](const C& c) { return py::float_(c.options.fit.max_axis_spread); },
       [](C& c, py::handle v) { c.options.fit.max_axis_spread = number<double>(v, "max_axis_spread"); }},
      {"multiresolution",
       "'auto': a mesh of at least coarse_above triangles is partitioned on a coarse copy; 'off' (or "
       "True / False)",
       [](const C& c) { return py::str(c.options.multiresolution.enabled ? "auto" : "off"); },
       [](C& c, py::handle v) {
         if (PyBool_Check(v.ptr()))
           c.options.multiresolution.enabled = v.cast<bool>();
         else
           c.options.multiresolution.enabled =
               choice<bool>(v, "multiresolution", {{"auto", true}, {"off", false}});
       }},
      {"coarse_above", "triangles from which multiresolution='auto' works on a coarse copy",
       [](const C& c) { return py::int_(c.options.multiresolution.min_faces); },
       [](C& c, py::handle v) {
         const long long n = number<long long>(v, "coarse_above");
         if (n < 1) throw UsageError("coarse_above must be at least 1 (got " + std::to_string(n) + ")");
         c.options.multiresolution.min_faces = static_cast<std::size_t>(n);
       }},
      {"coarse_faces", "triangles of the coarse copy (about; >= 1000)",
       [](const C& c) { return py::int_(c.options.multiresolution.coarse_faces); },
       [](C& c, py::handle v) {
         const long long n = number<long long>(v, "coarse_faces");
         if (n < 1000) throw UsageError("coarse_faces must be at least 1000 (got " + std::to_string(n) + ")");
         c.options.multiresolution.coarse_faces = static_cast<std::size_t>(n);
       }},
      {"fine_iterations", "Lloyd iterations on the full mesh after the coarse copy (at most)",
       [](const C& c) { return py::int_(c.options.multiresolution.fine.max_iterations); },
       [](C& c, py::handle v) {
         c.options.multiresolution.fine.max_iterations = number<int>(v, "fine_iterations");
       }},
      {"threads", "threads of the parallel loops (0: every core); the result is the same at any count",
       [](const C& c) { return py::int_(c.threads); },
       [](C& c, py::handle v) {
         c.threads = number<int>(v, "threads");
         if (c.threads < 0 || c.threads > 1024)
           throw UsageError("threads must be in 0..1024 (got " + std::to_string(c.threads) + ")");
       }},
      {"progress",
       "None, or a callable called after each step with a dict (phase, stage, iteration, proxies, "
       "energy, fraction); an exception it raises stops the run",
       [](const C& c) { return c.progress; },
       [](C& c, py::handle v) {
         if (!v.is_none() && !PyCallable_Check(v.ptr()))
           throw py::type_error("approximate(): progress must be None or callable (got " + py_type_name(v) + ")");
         c.progress = py::reinterpret_borrow<py::object>(v);
       }},
  };
  return table;
}

ApproximateCall defaults() {
  ApproximateCall call;
  call.primitives = default_primitives();
  return call;
}

}  // namespace

ApproximateCall parse_options(const py::kwargs& given) {
  ApproximateCall call = defaults();
  for (const auto& [key, value] : given) {
    const std::string name = py::str(key);
    bool known = false;
    for (const Keyword& k : keywords())
      if (name == k.name) {
        k.set(call, value);
        known = true;
      }
    if (!known) throw py::type_error("approximate() got an unexpected keyword argument '" + name + "'");
  }
  try {
    validate(call.options);
  } catch (const UsageError& e) {
    // The library names Options' fields; the caller wrote the keywords.
    std::string what = e.what();
    for (const auto& [field, keyword] : {std::pair<std::string, std::string>{"planar.max_iterations", "max_iterations"},
                                         {"planar.tolerance", "tolerance"},
                                         {"planar.patience", "patience"},
                                         {"planar.teleport_iterations", "teleport_iterations"},
                                         {"hybrid.max_iterations", "max_iterations"},
                                         {"hybrid.tolerance", "hybrid_tolerance"},
                                         {"hybrid.patience", "hybrid_patience"},
                                         {"hybrid.teleport_iterations", "hybrid_teleport_iterations"},
                                         {"max_teleports", "teleports"},
                                         {"fit.max_radius_ratio", "max_radius_ratio"},
                                         {"fit.max_axis_spread", "max_axis_spread"},
                                         {"multiresolution.coarse_faces", "coarse_faces"},
                                         {"multiresolution.coarse_above", "coarse_above"}})
      if (what.rfind(field, 0) == 0) {
        what = keyword + what.substr(field.size());
        break;
      }
    throw UsageError(what);
  }
  return call;
}

void bind_options(py::module_& m) {
  m.def(
      "option_defaults",
      [] {
        const ApproximateCall call = defaults();
        py::dict d;
        for (const Keyword& k : keywords()) d[k.name] = k.get(call);
        return d;
      },
      "approximate()'s keywords and their defaults (those of the library), in order");
  m.def(
      "option_help",
      [] {
        py::dict d;
        for (const Keyword& k : keywords()) d[k.name] = k.help;
        return d;
      },
      "What each of approximate()'s keywords means");
}

}  // namespace hvsa::python
