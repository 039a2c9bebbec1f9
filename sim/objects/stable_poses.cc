#include "sim/objects/stable_poses.h"

#include <LinearMath/btConvexHullComputer.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "sim/core/convert.h"

namespace vantage::sim {
namespace {

struct HullFace {
  std::vector<Eigen::Vector3d> loop;             // counter-clockwise seen from outside
  std::vector<int> neighbour;                    // face across edge loop[k] → loop[k+1]
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  // outward unit normal
  double d = 0.0;                                // plane n·x = d
};

std::vector<HullFace> HullFaces(const TriangleMesh& mesh) {
  btConvexHullComputer hull;
  hull.compute(mesh.vertices_M[0].data(), static_cast<int>(sizeof(Eigen::Vector3d)),
               static_cast<int>(mesh.vertices_M.size()), 0.0F, 0.0F);
  std::vector<int> face_of_edge(static_cast<std::size_t>(hull.edges.size()), -1);
  std::vector<HullFace> faces(static_cast<std::size_t>(hull.faces.size()));
  const btConvexHullComputer::Edge* base = &hull.edges[0];
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btConvexHullComputer::Edge* e = first;
    do {
      face_of_edge[static_cast<std::size_t>(e - base)] = f;
      const int v = hull.original_vertex_index[e->getSourceVertex()];
      faces[f].loop.push_back(mesh.vertices_M[static_cast<std::size_t>(v)]);
      e = e->getNextEdgeOfFace();
    } while (e != first);
  }
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btConvexHullComputer::Edge* e = first;
    do {
      faces[f].neighbour.push_back(
          face_of_edge[static_cast<std::size_t>(e->getReverseEdge() - base)]);
      e = e->getNextEdgeOfFace();
    } while (e != first);
    // Newell's normal of the polygon.
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    const auto& loop = faces[f].loop;
    for (std::size_t k = 0; k < loop.size(); ++k) n += loop[k].cross(loop[(k + 1) % loop.size()]);
    faces[f].n = n.normalized();
  }
  // Orientation: outward normals point away from the hull's centroid.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (const HullFace& f : faces) {
    for (const auto& p : f.loop) centre += p;
    count += f.loop.size();
  }
  centre /= static_cast<double>(std::max<std::size_t>(count, 1));
  for (HullFace& f : faces) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : f.loop) mean += p;
    mean /= static_cast<double>(f.loop.size());
    if (f.n.dot(mean - centre) < 0.0) {
      f.n = -f.n;
      std::reverse(f.loop.begin(), f.loop.end());
      // neighbour[k] was across loop[k]→loop[k+1]; after reversal edge k is old edge n-2-k.
      std::vector<int> nb(f.neighbour.size());
      const std::size_t m = f.loop.size();
      for (std::size_t k = 0; k < m; ++k) nb[k] = f.neighbour[(2 * m - 2 - k) % m];
      f.neighbour = nb;
    }
    f.d = f.n.dot(mean);
  }
  return faces;
}

// Hull triangles merged into support facets. Bullet's hull triangulates coplanar faces, and a
// polygonal rim or a faceted scan leaves neighbouring faces that differ by a fraction of a degree:
// an object whose centre of mass projects onto such a ridge balances on both faces at once (the
// frying pan upside down, on its rim and the end of its handle). Faces are grouped by region
// growing from the largest one: a neighbour joins when its normal lies within
// `merge_rad` of the seed's and its vertices within `merge_depth_m` of the seed's plane. Growth
// compares with the seed, not with the last face added, so a finely faceted curve is not
// flattened. Each facet keeps its boundary edges, CCW about its normal, and the facet across each.
struct Facet {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> edges;
  std::vector<int> across;
};

std::vector<Facet> MergeFaces(const std::vector<HullFace>& faces, double merge_rad,
                              double merge_depth_m) {
  const int nf = static_cast<int>(faces.size());
  std::vector<double> area(faces.size());
  for (int f = 0; f < nf; ++f) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    const auto& loop = faces[f].loop;
    for (std::size_t k = 0; k < loop.size(); ++k) n += loop[k].cross(loop[(k + 1) % loop.size()]);
    area[f] = 0.5 * n.norm();
  }
  std::vector<int> seeds(faces.size());
  for (int f = 0; f < nf; ++f) seeds[f] = f;
  std::stable_sort(seeds.begin(), seeds.end(), [&](int a, int b) { return area[a] > area[b]; });
  const double min_cos = std::cos(merge_rad);
  std::vector<int> facet_of(faces.size(), -1);
  std::vector<Facet> facets;
  for (const int seed : seeds) {
    if (facet_of[seed] >= 0) continue;
    const int id = static_cast<int>(facets.size());
    facets.emplace_back();
    const HullFace& s = faces[seed];
    std::vector<int> members{seed};
    facet_of[seed] = id;
    bool all_coplanar = true;
    for (std::size_t next = 0; next < members.size(); ++next) {
      for (const int g : faces[members[next]].neighbour) {
        if (g < 0 || facet_of[g] >= 0) continue;
        const bool coplanar =
            faces[g].n.dot(s.n) > 1.0 - 1e-10 && std::abs(faces[g].d - s.d) < 1e-8;
        bool joins = coplanar;
        if (!joins && faces[g].n.dot(s.n) >= min_cos) {
          joins = std::all_of(faces[g].loop.begin(), faces[g].loop.end(), [&](const auto& p) {
            return std::abs(s.n.dot(p) - s.d) <= merge_depth_m;
          });
        }
        if (!joins) continue;
        all_coplanar = all_coplanar && coplanar;
        facet_of[g] = id;
        members.push_back(g);
      }
    }
    Facet& facet = facets.back();
    facet.n = s.n;
    facet.d = s.d;
    if (!all_coplanar) {
      // The plane the facet rests on: the area-weighted mean normal, touching its highest vertex.
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for (const int m : members) n += area[m] * faces[m].n;
      facet.n = n.normalized();
      facet.d = -1e18;
      for (const int m : members) {
        for (const auto& p : faces[m].loop) facet.d = std::max(facet.d, facet.n.dot(p));
      }
    }
  }
  // Number the facets by their first hull face, whatever the growth order.
  std::vector<int> first(facets.size(), nf);
  for (int f = 0; f < nf; ++f) first[facet_of[f]] = std::min(first[facet_of[f]], f);
  std::vector<int> rank(facets.size());
  for (std::size_t i = 0; i < rank.size(); ++i) rank[i] = static_cast<int>(i);
  std::sort(rank.begin(), rank.end(), [&](int a, int b) { return first[a] < first[b]; });
  std::vector<int> renumber(facets.size());
  std::vector<Facet> sorted(facets.size());
  for (std::size_t i = 0; i < rank.size(); ++i) {
    renumber[rank[i]] = static_cast<int>(i);
    sorted[i] = facets[rank[i]];
  }
  facets = std::move(sorted);
  for (int& id : facet_of) id = renumber[id];
  for (int f = 0; f < nf; ++f) {
    Facet& facet = facets[facet_of[f]];
    const auto& loop = faces[f].loop;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int g = faces[f].neighbour[k];
      const int other = g < 0 ? -1 : facet_of[g];
      if (other == facet_of[f]) continue;  // inner edge of the merged facet
      facet.edges.emplace_back(loop[k], loop[(k + 1) % loop.size()]);
      facet.across.push_back(other);
    }
  }
  return facets;
}

// The most negative signed distance of the projected centre of mass to the facet's boundary
// edges (positive: inside), and which edge that is.
std::pair<double, std::size_t> WorstEdge(const Facet& f, const Eigen::Vector3d& com) {
  const Eigen::Vector3d c = com - (f.n.dot(com) - f.d) * f.n;
  double worst = 1e9;
  std::size_t edge = 0;
  for (std::size_t k = 0; k < f.edges.size(); ++k) {
    const auto& [a, b] = f.edges[k];
    const Eigen::Vector3d inward = f.n.cross(b - a).normalized();
    const double dist = inward.dot(c - a);
    if (dist < worst) {
      worst = dist;
      edge = k;
    }
  }
  return {worst, edge};
}

double TiltTo(const Eigen::Vector3d& down, const Eigen::Vector3d& axis) {
  return std::acos(std::clamp(down.dot(axis), -1.0, 1.0));
}

}  // namespace

std::vector<planner::StablePose> ComputeStablePoses(const TriangleMesh& mesh_O,
                                                    const Eigen::Vector3d& com_O,
                                                    const StablePoseOptions& options) {
  const std::vector<Facet> faces =
      MergeFaces(HullFaces(mesh_O), options.ridge_merge_rad, options.ridge_merge_depth_m);
  const int nf = static_cast<int>(faces.size());
  std::vector<bool> stable(faces.size());
  for (int f = 0; f < nf; ++f) {
    stable[f] = WorstEdge(faces[f], com_O).first >= options.inside_margin_m;
  }
  std::vector<int> hits(faces.size(), 0);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < options.directions; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / options.directions;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const Eigen::Vector3d dir(r * std::cos(golden * i), r * std::sin(golden * i), z);
    // The face the object first lands on when gravity points along dir (in O).
    int face = -1;
    double best = 1e18;
    for (int f = 0; f < nf; ++f) {
      const double cosine = faces[f].n.dot(dir);
      if (cosine <= 1e-12) continue;
      const double t = (faces[f].d - faces[f].n.dot(com_O)) / cosine;
      if (t < best) {
        best = t;
        face = f;
      }
    }
    // Tip over the edge the centre of mass lies beyond until it rests.
    for (int step = 0; face >= 0 && !stable[face] && step < nf; ++step) {
      const auto [dist, edge] = WorstEdge(faces[face], com_O);
      (void)dist;
      face = faces[face].across[edge];
    }
    if (face >= 0 && stable[face]) ++hits[face];
  }

  // Group equivalent faces: same normal, or same tilt to the axis of a body of revolution.
  struct Group {
    int face;
    int hits;
  };
  std::vector<Group> groups;
  std::vector<int> order;
  for (int f = 0; f < nf; ++f) {
    if (hits[f] > 0) order.push_back(f);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return hits[a] > hits[b]; });
  constexpr double kSameRad = 1.0 * std::numbers::pi / 180.0;
  std::vector<Eigen::Matrix3d> motions{Eigen::Matrix3d::Identity()};
  for (int k = 1; k < options.nfold_order; ++k) {
    motions.push_back(Eigen::AngleAxisd(2.0 * std::numbers::pi * k / options.nfold_order,
                                        options.nfold_axis_O.normalized())
                          .toRotationMatrix());
  }
  for (const int f : order) {
    bool merged = false;
    for (Group& g : groups) {
      bool same = false;
      if (options.revolution_axis_O) {
        same = std::abs(TiltTo(faces[f].n, *options.revolution_axis_O) -
                        TiltTo(faces[g.face].n, *options.revolution_axis_O)) < 2.0 * kSameRad;
      } else if (std::abs(faces[f].d - faces[g.face].d) < 0.002) {
        for (const Eigen::Matrix3d& S : motions) {
          same = same || std::acos(std::clamp(faces[f].n.dot(S * faces[g.face].n), -1.0, 1.0)) <
                             options.merge_angle_rad;
        }
      }
      if (same) {
        g.hits += hits[f];
        merged = true;
        break;
      }
    }
    if (!merged) groups.push_back({f, hits[f]});
  }
  int total = 0;
  for (const Group& g : groups) {
    if (static_cast<double>(g.hits) / options.directions >= options.min_probability) {
      total += g.hits;
    }
  }
  std::vector<planner::StablePose> poses;
  for (const Group& g : groups) {
    if (static_cast<double>(g.hits) / options.directions < options.min_probability) continue;
    planner::StablePose pose;
    const Facet& face = faces[g.face];
    Eigen::Vector3d n = face.n;
    // Snap normals within 1e-9 of an axis (the generator's flat bases) so the pose is exact.
    for (int k = 0; k < 3; ++k) {
      if (std::abs(std::abs(n[k]) - 1.0) < 1e-9) n = Eigen::Vector3d::Unit(k) * (n[k] > 0 ? 1 : -1);
    }
    if ((n + Eigen::Vector3d::UnitZ()).norm() < 1e-12) {
      pose.R_PO.setIdentity();
    } else if ((n - Eigen::Vector3d::UnitZ()).norm() < 1e-12) {
      pose.R_PO = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    } else {
      pose.R_PO =
          Eigen::Quaterniond::FromTwoVectors(n, -Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }
    double lowest = 1e9;
    for (const auto& v : mesh_O.vertices_M) lowest = std::min(lowest, (pose.R_PO * v).z());
    pose.z_m = -lowest;
    pose.probability = static_cast<double>(g.hits) / total;
    poses.push_back(pose);
  }
  return poses;
}

DropResult DropOnPlane(const std::vector<TriangleMesh>& convex_pieces_O,
                       const Eigen::Vector3d& com_O, double mass_kg,
                       const planner::StablePose& pose, double drop_height_m,
                       const std::optional<Eigen::Vector3d>& revolution_axis_O,
                       const Eigen::Matrix3d& start_tilt_P) {
  // A private world; members are destroyed in reverse order, bodies removed first.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, -9.81F));

  btStaticPlaneShape ground_shape(btVector3(0, 0, 1), 0);
  btRigidBody ground(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &ground_shape));
  ground.setFriction(0.8F);
  world.addRigidBody(&ground);

  std::vector<std::unique_ptr<btConvexHullShape>> hulls;
  btCompoundShape compound;
  for (const TriangleMesh& piece : convex_pieces_O) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const auto& v : piece.vertices_M) hull->addPoint(ToBullet(v - com_O), false);
    hull->recalcLocalAabb();
    hull->setMargin(0.0005F);
    btTransform identity;
    identity.setIdentity();
    compound.addChildShape(identity, hull.get());
    hulls.push_back(std::move(hull));
  }
  btVector3 inertia(0, 0, 0);
  compound.calculateLocalInertia(static_cast<btScalar>(mass_kg), inertia);

  Eigen::Isometry3d X_WO = pose.X_PO();
  X_WO.linear() = start_tilt_P * pose.R_PO;
  X_WO.translation().z() += drop_height_m;
  Eigen::Isometry3d X_OB = Eigen::Isometry3d::Identity();
  X_OB.translation() = com_O;
  btDefaultMotionState motion(ToBullet(X_WO * X_OB));
  btRigidBody body(btRigidBody::btRigidBodyConstructionInfo(static_cast<btScalar>(mass_kg), &motion,
                                                            &compound, inertia));
  body.setFriction(0.8F);
  body.setRollingFriction(0.0F);
  body.setRestitution(0.0F);
  body.setActivationState(DISABLE_DEACTIVATION);
  world.addRigidBody(&body);

  for (int i = 0; i < 480; ++i) world.stepSimulation(1.0F / 240.0F, 1, 1.0F / 240.0F);

  const Eigen::Isometry3d X_WB = ToEigen(body.getWorldTransform());
  const Eigen::Isometry3d X_WO_end = X_WB * X_OB.inverse();
  DropResult result;
  const Eigen::Vector3d down_pose = pose.R_PO.transpose() * -Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d down_end = X_WO_end.linear().transpose() * -Eigen::Vector3d::UnitZ();
  if (revolution_axis_O) {
    result.tilt_error_rad =
        std::abs(TiltTo(down_end, *revolution_axis_O) - TiltTo(down_pose, *revolution_axis_O));
  } else {
    result.tilt_error_rad = std::acos(std::clamp(down_pose.dot(down_end), -1.0, 1.0));
  }
  result.final_down_O = down_end;
  result.final_speed_m_s = ToEigen(body.getLinearVelocity()).norm();
  result.final_height_error_m = X_WO_end.translation().z() - pose.z_m;

  world.removeRigidBody(&body);
  world.removeRigidBody(&ground);
  return result;
}

}  // namespace vantage::sim

namespace vantage::sim {

DropResult WorstDrop(const std::vector<TriangleMesh>& convex_pieces_O, const Eigen::Vector3d& com_O,
                     double mass_kg, const planner::StablePose& pose,
                     const std::optional<Eigen::Vector3d>& revolution_axis_O) {
  const double tilt = 0.5 * std::numbers::pi / 180.0;
  DropResult worst;
  for (int variant = 0; variant < 6; ++variant) {
    Eigen::Matrix3d start = Eigen::Matrix3d::Identity();
    if (variant >= 2) {
      const Eigen::Vector3d axis =
          variant < 4 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
      start = Eigen::AngleAxisd(variant % 2 == 0 ? tilt : -tilt, axis).toRotationMatrix();
    }
    const DropResult r = DropOnPlane(convex_pieces_O, com_O, mass_kg, pose,
                                     variant == 1 ? 0.02 : 0.01, revolution_axis_O, start);
    if (variant == 0 || r.tilt_error_rad > worst.tilt_error_rad) worst = r;
  }
  return worst;
}

}  // namespace vantage::sim
