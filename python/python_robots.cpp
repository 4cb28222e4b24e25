// Python robots under live certification (see python_robots.hpp).
#include "python_robots.hpp"

#include <fmt/format.h>

#include <utility>

namespace mrdfs::python {

namespace {

// The message's keys, made once: a dict is built for every decision, and
// interned keys spare a string per key per decision. Never freed: Python
// objects must not outlive the interpreter in a static destructor.
struct Keys {
  py::str type{"type"}, decide{"decide"}, run{"run"}, t{"t"}, robot{"robot"}, vertex{"vertex"}, root{"root"},
      degree{"degree"}, arrival_port{"arrival_port"}, ports{"ports"}, finished{"finished"},
      departures{"departures"}, visitors{"visitors"}, entrance{"entrance"}, last_left{"last_left"},
      here{"here"}, announced{"announced"}, port{"port"};
};

const Keys& keys() {
  static const Keys* const k = new Keys();
  return *k;
}

py::object port_or_none(Port p, Port none) { return p == none ? py::object(py::none()) : py::object(py::int_(p)); }

// Returns repr(value), cut to a length that fits a message.
std::string short_repr(const py::handle& value) {
  try {
    std::string text = py::repr(value).cast<std::string>();
    return text.size() <= 60 ? text : text.substr(0, 57) + "...";
  } catch (py::error_already_set&) {
    return "an object without repr";
  }
}

}  // namespace

py::dict observation_dict(const Observation& o) {
  const Keys& k = keys();
  py::list ports(o.ports.size());
  for (std::size_t p = 0; p < o.ports.size(); ++p) {
    py::dict port;
    port[k.finished] = py::bool_(o.ports[p].finished);
    port[k.departures] = py::int_(o.ports[p].departures);
    ports[p] = std::move(port);
  }
  py::list visitors(o.visitors.size());
  for (std::size_t i = 0; i < o.visitors.size(); ++i) {
    py::dict visitor;
    visitor[k.robot] = py::int_(o.visitors[i].robot);
    visitor[k.entrance] = port_or_none(o.visitors[i].entrance, kNoEntrance);
    visitor[k.last_left] = port_or_none(o.visitors[i].last_left, kNoPort);
    visitors[i] = std::move(visitor);
  }
  py::list here(o.here.size());
  for (std::size_t i = 0; i < o.here.size(); ++i) here[i] = py::int_(o.here[i]);
  py::list announced(o.announced.size());
  for (std::size_t i = 0; i < o.announced.size(); ++i) {
    py::dict announcement;
    announcement[k.robot] = py::int_(o.announced[i].first);
    announcement[k.port] = port_or_none(o.announced[i].second, kNoPort);
    announced[i] = std::move(announcement);
  }
  py::dict d;
  d[k.type] = k.decide;
  d[k.run] = py::int_(o.run);
  d[k.t] = py::int_(o.time);
  d[k.robot] = py::int_(o.robot);
  d[k.vertex] = py::int_(o.vertex);
  d[k.root] = py::bool_(o.root);
  d[k.degree] = py::int_(o.ports.size());
  d[k.arrival_port] = port_or_none(o.arrival_port, kNoPort);
  d[k.ports] = std::move(ports);
  d[k.visitors] = std::move(visitors);
  d[k.here] = std::move(here);
  d[k.announced] = std::move(announced);
  return d;
}

PythonRobots::PythonRobots(py::object robot_class, std::string name)
    : robot_class_(std::move(robot_class)), name_(std::move(name)) {
  if (!PyType_Check(robot_class_.ptr()))
    throw py::type_error(fmt::format("robot_class: expected a class whose instances have decide(observation), got {}",
                                     short_repr(robot_class_)));
  if (!py::hasattr(robot_class_, "decide") || !PyCallable_Check(robot_class_.attr("decide").ptr()))
    throw py::type_error(fmt::format("robot_class {}: it has no method decide(observation), which returns the port "
                                     "a robot takes or None",
                                     short_repr(robot_class_)));
}

void PythonRobots::fail(py::error_already_set& error, const std::string& during) {
  std::string what = error.what(), location;
  try {
    py::module_ tb = py::module_::import("traceback");
    traceback_ = py::str("").attr("join")(tb.attr("format_exception")(error.type(), error.value(), error.trace()))
                     .cast<std::string>();
    py::list only = tb.attr("format_exception_only")(error.type(), error.value());
    what = py::str(only[py::len(only) - 1]).attr("strip")().cast<std::string>();
    if (!error.trace().is_none()) {
      py::list frames = tb.attr("extract_tb")(error.trace());
      py::object last = frames[py::len(frames) - 1];
      py::module_ os_path = py::module_::import("os.path");
      location = fmt::format(" ({}, line {})", os_path.attr("basename")(last.attr("filename")).cast<std::string>(),
                             last.attr("lineno").cast<long>());
    }
  } catch (py::error_already_set&) {
    // The traceback module could not describe it: error.what() says enough.
  }
  throw ImplementationFailure(fmt::format("{} raised {}{}", during, what, location));
}

void PythonRobots::start_run(std::uint64_t run, std::size_t robots, const std::string&) {
  run_ = run;
  robots_.clear();
  decide_.clear();
  for (std::size_t i = 0; i < robots; ++i) {
    try {
      robots_.push_back(robot_class_());
      decide_.push_back(robots_.back().attr("decide"));
    } catch (py::error_already_set& error) {
      if (!error.matches(PyExc_Exception)) throw;
      fail(error, fmt::format("making robot {} for run {}", i, run));
    }
  }
}

Port PythonRobots::decide(const Observation& o) {
  const std::string who = fmt::format("robot {}'s decide at t = {}", o.robot, o.time);
  py::object answer;
  try {
    answer = decide_.at(o.robot)(observation_dict(o));
  } catch (py::error_already_set& error) {
    if (!error.matches(PyExc_Exception)) throw;
    fail(error, who);
  }
  if (answer.is_none()) return kNoPort;
  // A port is an int (or has __index__, as numpy's integers do); True is not
  // a port. 254 and above cannot be ports (the model's degree limit).
  if (!PyBool_Check(answer.ptr()) && PyIndex_Check(answer.ptr())) {
    py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(answer.ptr()));
    if (!index) {
      py::error_already_set error;
      if (!error.matches(PyExc_Exception)) throw error;
      fail(error, who + ": the __index__ of its answer");
    }
    int overflow = 0;
    long long value = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
    if (overflow == 0 && value >= 0 && value < 254) return static_cast<Port>(value);
  }
  const std::string expected = o.ports.empty() ? std::string("None (the vertex has no port)")
                                               : fmt::format("a port number (0 to {}) or None", o.ports.size() - 1);
  throw ImplementationFailure(fmt::format("{} returned {}: expected {}", who, short_repr(answer), expected));
}

void PythonRobots::crashed(std::uint64_t run, RobotId robot, std::uint32_t time) {
  py::object& gone = robots_.at(robot);
  if (!py::hasattr(gone, "crashed")) return;
  py::dict message;
  message["type"] = "crash";
  message["run"] = run;
  message["robot"] = robot;
  message["t"] = time;
  try {
    gone.attr("crashed")(message);
  } catch (py::error_already_set& error) {
    if (!error.matches(PyExc_Exception)) throw;
    fail(error, fmt::format("robot {}'s crashed at t = {}", robot, time));
  }
}

}  // namespace mrdfs::python
