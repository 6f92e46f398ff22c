// remps's random numbers (common/base/random.h) as a Python class with the
// subset of numpy.random.Generator's methods that environments use: random,
// uniform, normal, integers (each with numpy's `size` argument: None for a
// float, an int or a tuple for an array filled in C order).
//
// A PyRng either owns its generator (remps.Rng(seed) in Python) or is a view
// that the Python environment host points at the episode's generator for the
// duration of one reset() or step() call: a Python environment that draws from
// `self.np_random` then draws the very numbers a C++ environment would, in the
// same order, and its episodes depend only on their seed.

#ifndef REMPS_COMMON_PYTHON_BINDINGS_RNG_BINDING_H_
#define REMPS_COMMON_PYTHON_BINDINGS_RNG_BINDING_H_

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <stdexcept>
#include <vector>

#include "common/base/random.h"

namespace remps {

class PyRng {
 public:
  explicit PyRng(uint64_t seed) : owned_(seed), rng_(&*owned_) {}
  PyRng() = default;  // a view, pointed by the host
  PyRng(const PyRng&) = delete;
  PyRng& operator=(const PyRng&) = delete;

  void Point(Rng* rng) { rng_ = rng; }
  Rng& get() {
    if (rng_ == nullptr) {
      throw std::runtime_error(
          "np_random is usable only inside reset() and step(): remps points "
          "it at the episode's random stream during those calls");
    }
    return *rng_;
  }

 private:
  std::optional<Rng> owned_;
  Rng* rng_ = nullptr;
};

namespace rng_binding_internal {

namespace py = pybind11;

// A float when size is None, else an array of that shape filled by draw().
template <class Draw>
py::object Fill(const py::object& size, Draw draw) {
  if (size.is_none()) return py::float_(draw());
  std::vector<py::ssize_t> shape;
  if (py::isinstance<py::int_>(size)) {
    shape.push_back(size.cast<py::ssize_t>());
  } else {
    for (const auto& d : size.cast<py::sequence>()) {
      shape.push_back(d.cast<py::ssize_t>());
    }
  }
  for (py::ssize_t d : shape) {
    if (d < 0) throw py::value_error("size must not be negative");
  }
  py::array_t<double> out(shape);
  double* data = out.mutable_data();
  for (py::ssize_t k = 0; k < out.size(); ++k) data[k] = draw();
  return out;
}

}  // namespace rng_binding_internal

// Defines class `Rng` in `m`.
inline void DefineRngClass(pybind11::module_& m) {
  namespace py = pybind11;
  using rng_binding_internal::Fill;
  py::class_<PyRng>(m, "Rng",
                    "remps's random numbers (xoshiro256++, ziggurat normals) "
                    "with numpy.random.Generator's method names")
      .def(py::init<uint64_t>(), py::arg("seed"))
      .def("next_u64", [](PyRng& r) { return r.get()(); })
      .def(
          "random",
          [](PyRng& r, py::object size) {
            return Fill(size, [&] { return r.get().Uniform(); });
          },
          py::arg("size") = py::none(), "uniform in [0, 1)")
      .def(
          "uniform",
          [](PyRng& r, double low, double high, py::object size) {
            return Fill(size,
                        [&] { return low + (high - low) * r.get().Uniform(); });
          },
          py::arg("low") = 0.0, py::arg("high") = 1.0,
          py::arg("size") = py::none(), "low + (high − low) · U[0, 1)")
      .def(
          "normal",
          [](PyRng& r, double loc, double scale, py::object size) {
            return Fill(size, [&] { return loc + scale * r.get().Normal(); });
          },
          py::arg("loc") = 0.0, py::arg("scale") = 1.0,
          py::arg("size") = py::none(), "loc + scale · N(0, 1)")
      .def(
          "integers",
          [](PyRng& r, int64_t low, std::optional<int64_t> high) {
            if (!high) {
              high = low;
              low = 0;
            }
            if (*high <= low) throw py::value_error("integers: high <= low");
            const double span = static_cast<double>(*high - low);
            return low + static_cast<int64_t>(r.get().Uniform() * span);
          },
          py::arg("low"), py::arg("high") = py::none(),
          "an integer in [low, high), or [0, low) without high");
}

}  // namespace remps

#endif  // REMPS_COMMON_PYTHON_BINDINGS_RNG_BINDING_H_
