// Python robots under live certification: an mrdfs::Implementation whose
// decisions are made by Python objects, one per robot, in this process. At
// the start of every run it calls the robot class once per robot, so that
// every robot's memory starts empty, as the protocol's "run" message asks
// (docs/certify-protocol.md); each decision calls that robot's
// decide(observation) with the protocol's "decide" message as a dict, and a
// crash (crash:f) calls the crashed robot's crashed(message), if it has one,
// with the protocol's "crash" message as a dict.
//
// What a robot raises is the implementation's failure, not the suite's: an
// Exception becomes an ImplementationFailure naming the robot, the time, the
// exception and the line it came from, with the whole traceback kept for the
// certificate. KeyboardInterrupt and SystemExit (BaseException but not
// Exception) are the user's and propagate, ending the certification.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <vector>

#include "mrdfs/certify/live.hpp"

namespace mrdfs::python {

namespace py = pybind11;

// Returns the "decide" message of docs/certify-protocol.md for `observation`,
// as a dict with the same keys and values (null = None).
py::dict observation_dict(const Observation& observation);

class PythonRobots final : public Implementation {
 public:
  // `robot_class` is called with no argument to make each robot; `name` names
  // the implementation in the certificate. Throws TypeError (py::type_error)
  // if robot_class is not a class, or its instances would have no decide().
  PythonRobots(py::object robot_class, std::string name);

  std::string name() const override { return name_; }
  void start_run(std::uint64_t run, std::size_t robots, const std::string& instance) override;
  Port decide(const Observation& observation) override;
  void crashed(std::uint64_t run, RobotId robot, std::uint32_t time) override;
  void end_run(std::uint64_t) override {}

  // The run being played (its number in the certificate).
  std::uint64_t run() const { return run_; }
  // The Python traceback of the last failure that was an exception, or "".
  const std::string& traceback() const { return traceback_; }

 private:
  [[noreturn]] void fail(py::error_already_set& error, const std::string& during);

  py::object robot_class_;
  std::string name_;
  std::uint64_t run_ = 0;
  std::vector<py::object> robots_;  // the robots of the run
  std::vector<py::object> decide_;  // each robot's bound decide method
  std::string traceback_;
};

}  // namespace mrdfs::python
