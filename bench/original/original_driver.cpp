// original-driver: runs the authors' SUPG evaluation (Tarapore & Mouret 2015,
// daneshtarapore/robdyn-sferes exp/hexa_supg_hyperneat) on genomes given in a text file, for the
// fidelity check of bench/original/compare.py. Built only by bench/original/build_original.sh,
// against the authors' headers and sources extracted there (nothing of theirs is in this repository).
//
// What runs is theirs: gen::Hnn (gen_hnn.hpp) holding an nn2 DnnFF CPPN, their Params, their
// globals and init_simu (cut verbatim from hexa_supg_hyperneat.cpp by the build script), their
// robot::Hexapod (hexapod.cc), robdyn's servo/environment, and their Simu (simu.hpp), which does the
// whole evaluation in its constructor, exactly as FitSpace::_eval calls it. This file only fills the
// CPPN from the text file, calls init_simu and Simu, and prints what Simu recorded. It reaches no
// protected member: everything printed is public in their Simu (get_traj, get_contact,
// angles_forfft, servo_frequencies_max, end_time, covered_distance, final_pos, robot()); the probe
// reads ODE joints through ODE's own API (dBodyGetJoint).
//
// Genome text format (one or more genomes per file; '#' starts a comment line):
//   genome NAME
//   neuron ID ROLE ACTIVATION     ROLE = input|hidden|output, ACTIVATION = 0..4 as af_cppn.hpp
//                                 (0 sine, 1 sigmoid, 2 gaussian, 3 linear, 4 tanh(4 sin)); '-' for inputs
//   connection SOURCE TARGET WEIGHT   WEIGHT as a C99 hex float or decimal
//   end
// Inputs are listed in port order (x, y, timer, bias: the bias last), outputs in port order
// (o0 = SUPG output, o1 = offset). Connections are added in file order (their order in nn2's
// in-edge lists, hence in PfWSum's dot product). A weight must be one that a sferes EvoFloat gene
// can develop into exactly: w = float(g * 4 - 2); compare.py rounds weights so, and this driver
// refuses a weight it cannot reproduce bit for bit.
//
// Usage:
//   original-driver [--dump DIR] GENOMES...     evaluate; one JSON line per genome on stdout, and
//                                                with --dump, DIR/NAME.csv with one row per control step
//   original-driver --time N GENOMES...         evaluate each genome N times, print ms/evaluation
//   original-driver --probe                     print the servo angle / contact facts of the drop and clone
#include <Eigen/Core>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <boost/assign/list_of.hpp>
#include <boost/foreach.hpp>
#include <boost/multi_array.hpp>

#include <sferes/stc.hpp>
#include <sferes/misc.hpp>
#include <sferes/phen/parameters.hpp>
#include <sferes/gen/evo_float.hpp>
#include <sferes/fit/fitness.hpp>
#include <modules/nn2/phen_dnn.hpp>

#include "gen_hnn.hpp"
#include "phen_hnn.hpp"

#include "ode/box.hh"
#include "hexapod.hh"
#include "simu.hpp"

// The context hexa_supg_hyperneat.cpp gives these declarations.
using namespace sferes;
using namespace boost::assign;
using namespace sferes::gen::dnn;
using namespace sferes::gen::evo_float;
#include "params_globals_init_simu.hpp"  // struct Params, namespace global, init_simu (theirs, verbatim)

namespace {

// The types of hexa_supg_hyperneat.cpp's main().
typedef phen::Parameters<gen::EvoFloat<1, Params::cppn>, fit::FitDummy<>, Params::cppn> weight_t;
typedef gen::Hnn<weight_t, Params, Params::cppn> gen_t;
typedef gen_t::cppn_t cppn_t;
typedef Simu<gen_t> simu_t;

struct TextNeuron {
  unsigned id;
  std::string role;
  int activation;
};
struct TextConnection {
  unsigned source, target;
  double weight;
};
struct TextGenome {
  std::string name;
  std::vector<TextNeuron> neurons;
  std::vector<TextConnection> connections;
};

[[noreturn]] void Fail(const std::string& what) {
  std::cerr << "original-driver: " << what << std::endl;
  std::exit(2);
}

std::vector<TextGenome> ReadGenomes(const std::string& path) {
  std::ifstream in(path.c_str());
  if (!in) Fail("cannot open " + path);
  std::vector<TextGenome> out;
  std::string line;
  bool open = false;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ss(line);
    std::string key;
    if (!(ss >> key) || key[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(lineno);
    if (key == "genome") {
      if (open) Fail(where + ": 'genome' inside a genome");
      out.push_back(TextGenome());
      if (!(ss >> out.back().name)) Fail(where + ": genome without a name");
      open = true;
    } else if (key == "end") {
      if (!open) Fail(where + ": 'end' outside a genome");
      open = false;
    } else if (key == "neuron" && open) {
      TextNeuron n;
      std::string act;
      if (!(ss >> n.id >> n.role >> act)) Fail(where + ": bad neuron line");
      if (n.role != "input" && n.role != "hidden" && n.role != "output") Fail(where + ": bad role " + n.role);
      n.activation = act == "-" ? -1 : std::atoi(act.c_str());
      if (n.role != "input" && (n.activation < 0 || n.activation >= (int)nn::cppn::nb_functions))
        Fail(where + ": activation must be 0.." + std::to_string(nn::cppn::nb_functions - 1));
      out.back().neurons.push_back(n);
    } else if (key == "connection" && open) {
      TextConnection c;
      std::string w;
      if (!(ss >> c.source >> c.target >> w)) Fail(where + ": bad connection line");
      c.weight = std::strtod(w.c_str(), nullptr);
      out.back().connections.push_back(c);
    } else {
      Fail(where + ": unexpected '" + key + "'");
    }
  }
  if (open) Fail(path + ": last genome has no 'end'");
  return out;
}

// Fills `g` as gen::Hnn::random() + DnnFF mutations would have left it: inputs then outputs created by
// set_nb_inputs/set_nb_outputs, hidden neurons added by add_neuron, every edge a Parameters weight
// whose EvoFloat gene develops into the given weight.
void BuildCppn(const TextGenome& t, gen_t& g) {
  cppn_t& c = g.cppn();
  std::vector<const TextNeuron*> inputs, outputs, hidden;
  for (const TextNeuron& n : t.neurons)
    (n.role == "input" ? inputs : n.role == "output" ? outputs : hidden).push_back(&n);
  if (inputs.size() != Params::cppn::dnn::nb_inputs || outputs.size() != Params::cppn::dnn::nb_outputs)
    Fail(t.name + ": the SUPG CPPN has 4 inputs (x, y, timer, bias) and 2 outputs");
  c.set_nb_inputs(Params::cppn::dnn::nb_inputs);
  c.set_nb_outputs(Params::cppn::dnn::nb_outputs);
  std::map<unsigned, cppn_t::vertex_desc_t> vertex;
  typedef nn::cppn::AfParams<Params::cppn> afp_t;
  for (size_t i = 0; i < inputs.size(); ++i) vertex[inputs[i]->id] = c.get_input(i);
  for (size_t i = 0; i < outputs.size(); ++i) {
    vertex[outputs[i]->id] = c.get_output(i);
    afp_t a;
    a.set(outputs[i]->activation, 0.0f);
    c.get_graph()[c.get_output(i)].set_afparams(a);
  }
  for (const TextNeuron* n : hidden) {
    cppn_t::vertex_desc_t v = c.add_neuron("n");
    afp_t a;
    a.set(n->activation, 0.0f);
    c.get_graph()[v].set_afparams(a);
    vertex[n->id] = v;
  }
  for (const TextConnection& e : t.connections) {
    if (!vertex.count(e.source) || !vertex.count(e.target)) Fail(t.name + ": connection to an unknown neuron");
    weight_t w;
    const float gene = static_cast<float>((e.weight - Params::cppn::parameters::min) /
                                          (Params::cppn::parameters::max - Params::cppn::parameters::min));
    w.gen().data(0, gene);
    w.develop();
    if (static_cast<double>(w.data(0)) != e.weight) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s: weight %.17g is not a developed EvoFloat weight (gene %.9g gives %.9g)",
                    t.name.c_str(), e.weight, gene, w.data(0));
      Fail(buf);
    }
    c.add_connection(vertex[e.source], vertex[e.target], w);
  }
}

std::string Json(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// ---- the drop: their init_simu, plus a count-only replica of its loop ------------------------------
struct DropInfo {
  int steps = 0;          // physics steps the drop took (their loop variable s + 1 at exit)
  bool stabilized = false;
  bool replica_matches = false;  // the replica ended bit-identical to global::robot
};

// init_simu does not report how many steps the drop took; this replays its loop (same code, same
// order) in a separate environment, counting, and checks that it ends where global::robot ended.
DropInfo CountDrop() {
  DropInfo info;
  ode::Environment_hexa env(0.0f);
  robot::Hexapod rob(env, Eigen::Vector3d(0, 0, 0.1), global::brokenLegs);
  const float step = 0.001;
  env.set_gravity(0, 0, -9.81);
  int stab = 0;
  for (size_t s = 0; s < 1000 && !info.stabilized; ++s) {
    Eigen::Vector3d prev_pos = rob.pos();
    rob.next_step(step);
    env.next_step(step);
    ++info.steps;
    if ((rob.pos() - prev_pos).norm() < 1e-5) stab++;
    else stab = 0;
    if (stab > 100) info.stabilized = true;
  }
  info.replica_matches = true;
  for (size_t b = 0; b < rob.bodies().size(); ++b)
    if (rob.bodies()[b]->get_pos() != global::robot->bodies()[b]->get_pos()) info.replica_matches = false;
  return info;
}

// ---- one evaluation ------------------------------------------------------------------------------
struct Outcome {
  bool dead;
  bool died_in_run;  // Simu returned from inside its control loop (end_time never set)
  float covered_distance;
  double x, y;       // final_pos() when alive; the torso position when Simu returned otherwise
  float servo_frequencies_max;
  float end_time;
  size_t rows;
};

Outcome Evaluate(gen_t& g, const std::string& dump_path, size_t expected_rows) {
  g.init();  // as FitSpace::_eval: indiv.gen().init(), then the Simu
  simu_t simu(g, global::robot, global::brokenLegs, 5.0, global::env->angle);
  Outcome o;
  o.covered_distance = simu.covered_distance();
  o.dead = o.covered_distance < -1000.0;  // FitSpace::_eval's test
  const std::vector<Eigen::Vector3d>& traj = simu.get_traj();
  o.rows = traj.size();
  o.died_in_run = o.rows < expected_rows;
  if (!o.dead) {
    o.x = simu.final_pos()[0];
    o.y = simu.final_pos()[1];
  } else {
    o.x = simu.robot()->pos()[0];
    o.y = simu.robot()->pos()[1];
  }
  o.servo_frequencies_max = o.dead ? NAN : simu.servo_frequencies_max;  // set only for survivors
  o.end_time = o.died_in_run ? NAN : simu.end_time;                     // set only after the loop
  if (!dump_path.empty()) {
    std::ofstream out(dump_path.c_str());
    if (!out) Fail("cannot write " + dump_path);
    out << "row,torso_x,torso_y,torso_z";
    for (int leg = 0; leg < 6; ++leg) out << ",contact_leg" << leg;
    for (int leg = 0; leg < 6; ++leg)
      for (int j = 1; j <= 3; ++j) out << ",target_leg" << leg << "_s" << j;
    out << "\n";
    char buf[64];
    // angles_forfft has one more entry than the loop rows: moveRobot(rob, 0) runs once before the loop.
    const std::vector<std::vector<float> >& targets = simu.angles_forfft;
    for (size_t k = 0; k < traj.size(); ++k) {
      out << k;
      for (int a = 0; a < 3; ++a) {
        std::snprintf(buf, sizeof buf, ",%.17g", traj[k][a]);
        out << buf;
      }
      for (int leg = 0; leg < 6; ++leg) out << "," << (simu.get_contact(leg)[k] != 0 ? 1 : 0);
      for (int leg = 0; leg < 6; ++leg) {
        const float s1 = targets[k + 1][leg * 3 + 0], s2 = targets[k + 1][leg * 3 + 1];
        const float s[3] = {s1, s2, -s2};  // servo 3 gets -r[0] pi/4, as moveRobot sets it
        for (int j = 0; j < 3; ++j) {
          std::snprintf(buf, sizeof buf, ",%.9g", s[j]);
          out << buf;
        }
      }
      out << "\n";
    }
  }
  return o;
}

// ---- probe: what the servo reads on the first steps (findings for evosig) -------------------------
// The AMotor and hinge of the servo driving body `b` (its o2), found through ODE's joint lists.
void ServoJoints(dBodyID b, dJointID& amotor, dJointID& hinge) {
  amotor = hinge = nullptr;
  for (int i = 0; i < dBodyGetNumJoints(b); ++i) {
    dJointID j = dBodyGetJoint(b, i);
    if (dJointGetBody(j, 1) != b) continue;  // b is the servo's second body
    if (dJointGetType(j) == dJointTypeAMotor) amotor = j;
    if (dJointGetType(j) == dJointTypeHinge) hinge = j;
  }
}

template <typename R>
void PrintAngles(const char* what, R& rob) {
  std::printf("%s\n  servo: AMotor angle[0], hinge angle, robdyn _offset[0], in_contact(o2)\n", what);
  for (size_t k = 0; k < rob.servos().size(); ++k) {
    dJointID am, hi;
    ServoJoints(rob.bodies()[k + 1]->get_body(), am, hi);
    std::printf("  %2zu  % .17g  % .17g  % .9g  %d\n", k, dJointGetAMotorAngle(am, 0), dJointGetHingeAngle(hi),
                rob.servos()[k]->get_offset()[0], (int)rob.bodies()[k + 1]->get_in_contact());
  }
  std::printf("  torso in_contact %d\n", (int)rob.bodies()[0]->get_in_contact());
}

void Probe(const DropInfo& drop) {
  std::printf("ODE: double precision %d\n", (int)(sizeof(dReal) == 8));
  std::printf("drop: %d steps of 0.001 s, stabilized %d, replica bit-identical to global::robot %d\n", drop.steps,
              (int)drop.stabilized, (int)drop.replica_matches);
  {
    ode::Environment_hexa env(0.0f);
    robot::Hexapod rob(env, Eigen::Vector3d(0, 0, 0.1), global::brokenLegs);
    env.set_gravity(0, 0, -9.81);
    PrintAngles("freshly built robot, before its first step", rob);
    rob.next_step(0.001);
    env.next_step(0.001);
    PrintAngles("freshly built robot, after one drop step", rob);
  }
  PrintAngles("global::robot after init_simu (AMotor angle = Euler angle at the start of the last drop step)",
              *global::robot);
  {
    // A clone's servo measures (its AMotor angle, relative to the clone pose) + _offset, and _offset is
    // float(global AMotor angle) = the angle one drop step before the end: the difference below is a
    // constant bias of the measured angle for a whole evaluation.
    double bias[3] = {0, 0, 0};
    for (size_t k = 0; k < global::robot->servos().size(); ++k) {
      dJointID am, hi;
      ServoJoints(global::robot->bodies()[k + 1]->get_body(), am, hi);
      const double b = (double)(float)dJointGetAMotorAngle(am, 0) - dJointGetHingeAngle(hi);
      if (std::fabs(b) > std::fabs(bias[k % 3])) bias[k % 3] = b;
    }
    std::printf("clone measurement bias float(stale global AMotor angle) - global hinge angle, largest per joint:\n"
                "  s1 % .3e  s2 % .3e  s3 % .3e rad\n", bias[0], bias[1], bias[2]);
  }
  {
    ode::Environment_hexa env(global::env->angle);
    boost::shared_ptr<robot::Hexapod> rob = global::robot->clone(env);
    env.set_gravity(0, 0, -9.81);
    PrintAngles("clone in a fresh Environment_hexa, before its first step (what Simu starts from)", *rob);
    // Servo 0 of leg 0 given a target, to show the one-step lag and the sign of the AMotor angle.
    std::printf("clone, servo 1 (leg 0, s2) target 0.3 rad: per 0.015 s step k, hinge angle at the start of\n"
                "step k, AMotor angle at the start of step k (what the unmodified _asserv reads), AMotor angle after step k\n");
    dJointID am, hi;
    ServoJoints(rob->bodies()[2]->get_body(), am, hi);
    for (int k = 0; k < 6; ++k) {
      rob->servos()[1]->set_angle(0, 0.3);
      const double h = dJointGetHingeAngle(hi), read = dJointGetAMotorAngle(am, 0);
      rob->next_step(0.015);
      env.next_step(0.015);
      std::printf("  k=%d  hinge %.12f  read %.12f  after %.12f\n", k, h, read, dJointGetAMotorAngle(am, 0));
    }
  }
}

// As their main(): the robot before its environment, then ODE.
void Shutdown() {
  std::fflush(stdout);
  global::robot.reset();
  global::env.reset();
  dCloseODE();
}

}  // namespace

int main(int argc, char** argv) {
  std::string dump_dir;
  int time_n = 0;
  bool probe = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--dump" && i + 1 < argc) dump_dir = argv[++i];
    else if (a == "--time" && i + 1 < argc) time_n = std::atoi(argv[++i]);
    else if (a == "--probe") probe = true;
    else if (!a.empty() && a[0] == '-') Fail("unknown option " + a);
    else files.push_back(a);
  }

  dInitODE();
  init_simu(argc, argv, true);  // theirs: global::env, global::robot dropped with dt = 0.001
  const DropInfo drop = CountDrop();
  if (probe) {
    Probe(drop);
    Shutdown();
    return 0;
  }
  // Rows the loop records when it runs to the end: while (t < 5) with float t += 0.015f.
  size_t expected_rows = 0;
  for (float t = 0; t < 5.0; t += simu_t::step) ++expected_rows;

  std::vector<TextGenome> genomes;
  for (const std::string& f : files)
    for (const TextGenome& g : ReadGenomes(f)) genomes.push_back(g);

  if (time_n > 0) {
    // Timed: the evaluation only (gen init + Simu construction/destruction), no output inside.
    double total_ms = 0;
    long evals = 0;
    for (const TextGenome& t : genomes) {
      gen_t g;
      BuildCppn(t, g);
      const auto start = std::chrono::steady_clock::now();
      for (int r = 0; r < time_n; ++r) {
        g.init();
        simu_t simu(g, global::robot, global::brokenLegs, 5.0, global::env->angle);
      }
      total_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      evals += time_n;
    }
    std::printf("{\"evaluations\": %ld, \"ms_per_evaluation\": %.4f}\n", evals, total_ms / evals);
    Shutdown();
    return 0;
  }

  std::printf("{\"drop\": {\"steps\": %d, \"stabilized\": %s, \"replica_matches\": %s, \"torso\": [%s, %s, %s]}}\n",
              drop.steps, drop.stabilized ? "true" : "false", drop.replica_matches ? "true" : "false",
              Json(global::robot->pos()[0]).c_str(), Json(global::robot->pos()[1]).c_str(),
              Json(global::robot->pos()[2]).c_str());
  for (const TextGenome& t : genomes) {
    gen_t g;
    BuildCppn(t, g);
    const Outcome o = Evaluate(g, dump_dir.empty() ? "" : dump_dir + "/" + t.name + ".csv", expected_rows);
    std::printf("{\"name\": \"%s\", \"dead\": %s, \"died_in_run\": %s, \"covered_distance\": %s, \"x\": %s, "
                "\"y\": %s, \"rows\": %zu, \"servo_frequencies_max\": %s, \"end_time\": %s, \"drop_steps\": %d}\n",
                t.name.c_str(), o.dead ? "true" : "false", o.died_in_run ? "true" : "false",
                Json(o.covered_distance).c_str(), Json(o.x).c_str(), Json(o.y).c_str(), o.rows,
                Json(o.servo_frequencies_max).c_str(), Json(o.end_time).c_str(), drop.steps);
    std::fflush(stdout);
  }
  Shutdown();
  return 0;
}
