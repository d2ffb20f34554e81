// rotkit._rotkit: identify (rotkit/identify.hpp) on numpy arrays — which convention produced the
// unknown values, and the reading of values under a candidate's convention. The answer is the
// library's (hypotheses, residuals, classes, words, convert arguments); this file copies it into
// Python objects (python/rotkit/_identify.py wraps them).
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "marshal.hpp"
#include "rotkit/identify.hpp"

namespace rotkit_python {
namespace {

using rotkit::IdentifyCandidate;
using rotkit::IdentifyHypothesis;
using rotkit::IdentifyResult;

py::dict candidate_dict(const IdentifyCandidate& c) {
  py::dict d;
  d["hypothesis"] = c.hypothesis;
  d["family"] = c.family;
  d["format"] = c.format;
  d["unit"] = c.unit;
  d["angle_storage"] = c.angle_storage;
  d["direction"] = c.direction;
  d["quat_order"] = c.quat_order;
  d["product"] = c.product;
  d["layout"] = c.layout;
  d["frames"] = c.frames;
  d["residual"] = c.residual;
  d["tolerance"] = c.tolerance;
  d["consistent"] = c.consistent;
  d["class_id"] = c.class_id;
  d["worst_pair"] = c.worst_pair;
  d["convert_args"] = c.convert_args;
  d["convert_note"] = c.convert_note;
  d["words"] = c.words;
  return d;
}

py::dict result_dict(const IdentifyResult& r, const rotkit::Representation& known) {
  py::list candidates, classes;
  for (const IdentifyCandidate& c : r.candidates) candidates.append(candidate_dict(c));
  for (const rotkit::IdentifyClass& c : r.classes) {
    py::dict d;
    d["id"] = c.id;
    d["consistent"] = c.consistent;
    d["residual"] = c.residual;
    d["members"] = c.members;
    d["words"] = c.words;
    classes.append(d);
  }
  py::dict d;
  d["family"] = std::string(rotkit::to_string(r.family));
  d["known"] = known.name();
  d["pairs"] = r.pairs;
  d["hypotheses"] = r.hypotheses;
  d["tolerance"] = r.tolerance.value;
  d["tolerance_reason"] = r.tolerance.reason;
  d["fits"] = r.fits();
  d["consistent_count"] = r.consistent_count;
  d["consistent_classes"] = r.consistent_classes;
  d["ambiguous"] = r.ambiguous;
  d["all_consistent"] = r.all_consistent;
  d["known_identity"] = r.known_identity;
  d["truncated"] = r.truncated;
  d["summary"] = r.summary;
  d["candidates"] = candidates;
  d["classes"] = classes;
  if (r.separating) {
    py::dict s;
    const rotkit::UnitQuaternion<double>& q = r.separating->rotation;
    s["format"] = known.name();
    s["known_values"] = r.separating->known_values;
    s["quat_xyzw"] = std::vector<double>{q.x(), q.y(), q.z(), q.w()};
    s["splits_all"] = r.separating->splits_all;
    s["classes_split"] = r.separating->classes_split;
    s["words"] = r.separating->words;
    d["separating"] = s;
  } else {
    d["separating"] = py::none();
  }
  return d;
}

}  // namespace

void def_identify(py::module_& m) {
  py::class_<IdentifyHypothesis>(m, "IdentifyHypothesis",
                                 "One convention of identify's hypothesis space (rotkit/identify.hpp).")
      .def_property_readonly("words", &IdentifyHypothesis::words)
      .def_property_readonly("convert_args", &IdentifyHypothesis::convert_args)
      .def(
          "read",
          [](const IdentifyHypothesis& h, const Arr& unknown, Threads threads) {
            // R_AB of each row, read as the candidate's convert arguments read it (frames composed).
            const std::size_t n = count(unknown, rotkit::identify_value_count(h.family), "unknown");
            auto R = empty_out(n, 9);
            Call c(n, threads, false, true, false);
            const double* pu = unknown.data();
            double* pr = R.mutable_data();
            Report r;
            {
              const ReleaseGil nogil(n);
              r = rotkit::read_under_hypothesis(h, pu, pr, n, c.o);
            }
            return c.result(R, r);
          },
          py::arg("unknown"), py::arg("threads"),
          "read_under_hypothesis: (R (n, 9), status, None, invalid, 0, first_invalid).")
      .def("__eq__", [](const IdentifyHypothesis& a, const IdentifyHypothesis& b) { return a == b; })
      .def("__repr__", [](const IdentifyHypothesis& h) { return "<rotkit identify hypothesis: " + h.words() + ">"; });

  m.def(
      "identify",
      [](const std::string& known_format, const Arr& known, const Arr& unknown, const std::string& family,
         double tolerance, bool frames, bool known_degrees, Threads threads) {
        const rotkit::Representation in = rotkit::Representation::from_name(known_format);
        const std::optional<rotkit::IdentifyFamily> f = rotkit::identify_family_from_name(family);
        if (!f)
          throw rotkit::invalid_input("family must be one of " + rotkit::identify_family_names() + ", got \"" +
                                      family + "\"");
        const std::size_t n = count(known, in.value_count(), "known");
        const std::size_t nu = count(unknown, rotkit::identify_value_count(*f), "unknown");
        if (nu != n)
          throw rotkit::invalid_input("identify needs as many unknown rows as known rotations, got " +
                                      std::to_string(nu) + " and " + std::to_string(n));
        rotkit::IdentifyOptions o;
        o.tolerance = tolerance;  // radians; -1: from the data (IdentifyOptions)
        o.frames = frames;
        o.known_degrees = known_degrees;
        o.threads = threads;
        const double *pk = known.data(), *pu = unknown.data();
        IdentifyResult r;
        {
          const ReleaseGil nogil(n);
          r = rotkit::identify(in, pk, pu, n, *f, o);
        }
        return result_dict(r, in);
      },
      py::arg("known_format"), py::arg("known"), py::arg("unknown"), py::arg("family"), py::arg("tolerance"),
      py::arg("frames"), py::arg("known_degrees"), py::arg("threads"),
      "identify(): the answer as a dict (candidates with their hypothesis objects, classes, tolerance, ...).");
}

}  // namespace rotkit_python
