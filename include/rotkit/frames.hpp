// rotkit — a graph of named frames, each rotated relative to its parent (kinematic chains).
//
// Conventions: docs/CONVENTIONS.md §1. Each frame C has one parent P and a rotation R_PC
// (ᴾ_C R: C's unit vectors expressed in P, p_P = R_PC p_C), either fixed or a function of a
// joint variable q (radians for revolute joints). The rotation between any two frames is
//
//   R_AB = R_LAᵀ R_LB,     L = the lowest common ancestor of A and B,
//
// with R_LX the product of the parent-to-child rotations along the path from L down to X
// (Craig ch. 2; the lecture's "constrained objects"). Only the edges between A, L and B are
// multiplied: R_AA costs nothing, a parent/child pair costs one edge evaluation.
//
// The lecture's four-frame object, 0→1 Rz(θ1), 1→2 Rx(θ2), 2→3 Rz(45°), 3→4 Rx(θ3):
//
//   FrameGraphd g("0");
//   g.add_joint_frame("1", "0", Eigen::Vector3d::UnitZ());
//   g.add_joint_frame("2", "1", Eigen::Vector3d::UnitX());
//   g.add_fixed_frame("3", "2", RotationMatrixd::Rz(deg_to_rad(45.0)));
//   g.add_joint_frame("4", "3", Eigen::Vector3d::UnitX());
//   g.set_joint("1", th1); g.set_joint("2", th2); g.set_joint("4", th3);
//   RotationMatrixd R_04 = g.rotation("0", "4");   // Rz(θ1) Rx(θ2) Rz(45°) Rx(θ3)
//
// Errors are exceptions derived from rotkit::invalid_input, one type per mistake
// (unknown_frame, duplicate_frame, frame_cycle, disconnected_frames, not_a_joint; declared in
// errors.hpp with the rest of the tree), each with a message naming the frames involved.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "detail/checks.hpp"
#include "detail/numeric.hpp"
#include "errors.hpp"
#include "rotation_matrix.hpp"

namespace rotkit {

/// A forest of named frames (usually one tree under a root such as "world"). Not thread-safe
/// for concurrent modification; const queries may run concurrently.
template <typename T>
class FrameGraph {
 public:
  using Scalar = T;
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  /// q ↦ R_PC(q) for a joint frame of general form.
  using JointFunction = std::function<RotationMatrix<T>(const T&)>;

  /// A graph with one root frame (identity orientation; it has no parent).
  /// @throws invalid_input for an empty name.
  explicit FrameGraph(const std::string& root = "world") { insert(root, npos, Edge{}, "FrameGraph"); }

  /// Adds another root: a frame with no parent, starting a separate tree. Rotations between
  /// frames of different trees are undefined (disconnected_frames) until one tree is attached
  /// to the other with reparent().
  /// @throws duplicate_frame if the name exists; invalid_input for an empty name.
  void add_root(const std::string& name) { insert(name, npos, Edge{}, "FrameGraph::add_root"); }

  /// Adds frame `name` under `parent`, rigidly rotated by R_parent_name.
  /// @throws duplicate_frame, unknown_frame (parent), invalid_input (empty name).
  void add_fixed_frame(const std::string& name, const std::string& parent, const RotationMatrix<T>& R_parent_name) {
    Edge e;
    e.offset = R_parent_name;
    insert(name, index_of(parent, "FrameGraph::add_fixed_frame"), e, "FrameGraph::add_fixed_frame");
  }

  /// Adds a revolute joint frame: R_parent_name(q) = R_offset · Rot(axis, q), the rotation by
  /// q radians about the unit `axis` (expressed in the frame after the offset, i.e. in `name`
  /// itself, which the rotation leaves fixed). The standard axes (exactly e_x, e_y, e_z) use
  /// Rx/Ry/Rz. The joint variable starts at q0.
  /// @throws duplicate_frame, unknown_frame, invalid_input (empty name, non-unit axis),
  ///   non_finite_input (NaN/Inf axis or q0).
  void add_joint_frame(const std::string& name, const std::string& parent, const Vector3& axis,
                       const RotationMatrix<T>& R_offset = RotationMatrix<T>(), const T& q0 = T(0)) {
    detail::require_axis_angle<T>(axis, q0, "FrameGraph::add_joint_frame");
    Edge e;
    e.joint = true;
    e.offset = R_offset;
    e.axis = axis;
    e.axis_code = -1;
    for (int k = 0; k < 3; ++k)
      if (axis == Vector3::Unit(k)) e.axis_code = k;
    e.q = q0;
    insert(name, index_of(parent, "FrameGraph::add_joint_frame"), e, "FrameGraph::add_joint_frame");
  }

  /// Adds a joint frame of general form: R_parent_name = f(q) (e.g. a coupled or geared joint).
  /// f is called at every query that crosses this edge, with the current joint variable; it
  /// returns a RotationMatrix, so its result is a rotation. The joint variable starts at q0.
  /// @throws duplicate_frame, unknown_frame, invalid_input (empty name or empty f),
  ///   non_finite_input (NaN/Inf q0).
  void add_joint_frame(const std::string& name, const std::string& parent, JointFunction f, const T& q0 = T(0)) {
    if (!f) throw invalid_input("FrameGraph::add_joint_frame", "the joint function for \"" + name + "\" is empty");
    detail::require_finite(q0, "FrameGraph::add_joint_frame", "the joint variable");
    Edge e;
    e.joint = true;
    e.fn = std::move(f);
    e.q = q0;
    insert(name, index_of(parent, "FrameGraph::add_joint_frame"), e, "FrameGraph::add_joint_frame");
  }

  /// Sets the joint variable of frame `name` (radians for revolute joints).
  /// @throws unknown_frame; not_a_joint if the frame is fixed or a root; non_finite_input.
  void set_joint(const std::string& name, const T& q) {
    detail::require_finite(q, "FrameGraph::set_joint", "the joint variable");
    Node& n = nodes_[joint_index(name, "FrameGraph::set_joint")];
    n.edge.q = q;
  }

  /// The joint variable of frame `name`. @throws unknown_frame, not_a_joint.
  T joint(const std::string& name) const { return nodes_[joint_index(name, "FrameGraph::joint")].edge.q; }

  /// Moves frame `name` (with its subtree) under `new_parent` with the fixed rotation
  /// R_newparent_name, making it a fixed frame (e.g. an object picked up by a gripper).
  /// @throws unknown_frame; frame_cycle if new_parent is `name` or one of its descendants.
  void reparent(const std::string& name, const std::string& new_parent, const RotationMatrix<T>& R_newparent_name) {
    const size_t c = index_of(name, "FrameGraph::reparent"), p = index_of(new_parent, "FrameGraph::reparent");
    for (size_t a = p; a != npos; a = nodes_[a].parent)
      if (a == c)
        throw frame_cycle("FrameGraph::reparent", "attaching \"" + name + "\" under \"" + new_parent + "\" " +
                          (p == c ? std::string("(itself)") : "(one of its descendants: " + path_string(p, c) + ")") +
                          " would create a cycle; a frame's parent chain must end at a root");
    nodes_[c].parent = p;
    nodes_[c].edge = Edge{};
    nodes_[c].edge.offset = R_newparent_name;
  }

  /// Does the graph contain a frame with this name?
  bool has_frame(const std::string& name) const { return index_.count(name) != 0; }
  /// The parent's name ("" for a root). @throws unknown_frame.
  std::string parent(const std::string& name) const {
    const size_t p = nodes_[index_of(name, "FrameGraph::parent")].parent;
    return p == npos ? std::string() : nodes_[p].name;
  }
  /// Names of all frames, in insertion order.
  std::vector<std::string> frames() const {
    std::vector<std::string> out;
    for (const Node& n : nodes_) out.push_back(n.name);
    return out;
  }

  /// The rotation of `parent`-to-`name` at the current joint variable: R_parent_name.
  /// @throws unknown_frame; invalid_input for a root (it has no parent).
  RotationMatrix<T> rotation_to_parent(const std::string& name) const {
    const size_t i = index_of(name, "FrameGraph::rotation_to_parent");
    if (nodes_[i].parent == npos)
      throw invalid_input("FrameGraph::rotation_to_parent", "\"" + name + "\" is a root; it has no parent");
    return edge_rotation(i);
  }

  /// R_AB: frame B seen from frame A (p_A = R_AB p_B), at the current joint variables,
  /// through the lowest common ancestor.
  /// @throws unknown_frame; disconnected_frames if A and B are in different trees.
  RotationMatrix<T> rotation(const std::string& A, const std::string& B) const {
    return rotation(A, B, "FrameGraph::rotation");
  }

  /// Re-expresses a vector: p_A = R_AB p_B. @throws as rotation().
  Vector3 express(const Vector3& p_B, const std::string& B, const std::string& A) const {
    return rotation(A, B, "FrameGraph::express") * p_B;
  }

 private:
  /// rotation(A, B), with `who` (the public function the caller called) named in the messages.
  RotationMatrix<T> rotation(const std::string& A, const std::string& B, const char* who) const {
    const size_t a = index_of(A, who), b = index_of(B, who);
    if (a == b) return RotationMatrix<T>();
    const size_t l = common_ancestor(a, b);
    if (l == npos)
      throw disconnected_frames(who, "\"" + A + "\" (tree of \"" + nodes_[root_of(a)].name +
                                "\") and \"" + B + "\" (tree of \"" + nodes_[root_of(b)].name +
                                "\") have no common ancestor, so no rotation relates them. Attach one tree to the "
                                "other with reparent()");
    if (l == a) return down_product(l, b);
    if (l == b) return down_product(l, a).inverse();
    return down_product(l, a).inverse() * down_product(l, b);
  }

  static constexpr size_t npos = static_cast<size_t>(-1);

  struct Edge {
    bool joint = false;
    RotationMatrix<T> offset;  // fixed rotation (fixed frames), or the offset before the joint
    Vector3 axis = Vector3::UnitZ();
    int axis_code = 2;  // 0, 1, 2: standard axis; -1: general
    JointFunction fn;   // general joint (then offset and axis are unused)
    T q{0};
  };
  struct Node {
    std::string name;
    size_t parent;
    Edge edge;
  };

  void insert(const std::string& name, size_t parent, Edge e, const char* who) {
    if (name.empty()) throw invalid_input(who, "a frame name must not be empty");
    if (has_frame(name))
      throw duplicate_frame(who, "a frame named \"" + name + "\" already exists (parent \"" +
                            parent_name(index_.at(name)) + "\"); frame names must be unique");
    index_.emplace(name, nodes_.size());
    nodes_.push_back(Node{name, parent, std::move(e)});
  }

  std::string parent_name(size_t i) const {
    return nodes_[i].parent == npos ? std::string("none: a root") : nodes_[nodes_[i].parent].name;
  }

  size_t index_of(const std::string& name, const char* who) const {
    const auto it = index_.find(name);
    if (it == index_.end()) {
      std::string known;
      for (size_t i = 0; i < nodes_.size() && i < 12; ++i) known += (i ? ", \"" : "\"") + nodes_[i].name + "\"";
      if (nodes_.size() > 12) known += ", ...";
      throw unknown_frame(who, "no frame named \"" + name +
                          "\" (known frames: " + known + ")");
    }
    return it->second;
  }

  size_t joint_index(const std::string& name, const char* who) const {
    const size_t i = index_of(name, who);
    if (!nodes_[i].edge.joint)
      throw not_a_joint(who, "frame \"" + name + "\" is " +
                        (nodes_[i].parent == npos ? "a root" : "fixed to its parent") + "; it has no joint variable");
    return i;
  }

  size_t depth(size_t i) const {
    size_t d = 0;
    for (size_t a = nodes_[i].parent; a != npos; a = nodes_[a].parent) ++d;
    return d;
  }
  size_t root_of(size_t i) const {
    while (nodes_[i].parent != npos) i = nodes_[i].parent;
    return i;
  }
  size_t common_ancestor(size_t a, size_t b) const {
    size_t da = depth(a), db = depth(b);
    while (da > db) a = nodes_[a].parent, --da;
    while (db > da) b = nodes_[b].parent, --db;
    while (a != b) {
      a = nodes_[a].parent;
      b = nodes_[b].parent;
      if (a == npos || b == npos) return npos;
    }
    return a;
  }
  std::string path_string(size_t from_descendant, size_t to_ancestor) const {
    std::string s = "\"" + nodes_[from_descendant].name + "\"";
    for (size_t a = from_descendant; a != to_ancestor;) {
      a = nodes_[a].parent;
      s += " → \"" + nodes_[a].name + "\"";
    }
    return s;
  }

  RotationMatrix<T> edge_rotation(size_t i) const {
    const Edge& e = nodes_[i].edge;
    if (!e.joint) return e.offset;
    if (e.fn) return e.fn(e.q);
    switch (e.axis_code) {
      case 0:
        return e.offset * RotationMatrix<T>::Rx(e.q);
      case 1:
        return e.offset * RotationMatrix<T>::Ry(e.q);
      case 2:
        return e.offset * RotationMatrix<T>::Rz(e.q);
      default:
        return e.offset * RotationMatrix<T>::from_axis_angle(e.axis, e.q);
    }
  }

  // R_LX for an ancestor L of X: the edges from X up to L, multiplied from the left.
  RotationMatrix<T> down_product(size_t l, size_t x) const {
    RotationMatrix<T> R = edge_rotation(x);
    for (size_t a = nodes_[x].parent; a != l; a = nodes_[a].parent) R = edge_rotation(a) * R;
    return R;
  }

  std::vector<Node> nodes_;
  std::unordered_map<std::string, size_t> index_;
};

using FrameGraphd = FrameGraph<double>;
using FrameGraphf = FrameGraph<float>;

}  // namespace rotkit
