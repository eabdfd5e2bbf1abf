// yade_abi.hpp - our own declarations of the few YADE 2023.02a (yade-double,
// Debian bookworm, x86_64) classes the demcontact shim touches.
// Licence: GPL-2.0-or-later, as YADE, whose classes these declarations mirror
// (the yade-plugin/ package; the core it calls is MIT OR Apache-2.0).
//
// Debian ships no YADE headers and YADE's source is not available here, so
// every declaration below was read off the binaries (see docs/yade.md,
// "How the ABI was established"):
//   - virtual function order: `readelf -rW` relocations of the exported
//     vtables (`nm -DC -S`: `vtable for yade::LawFunctor`, `yade::FrictPhys`,
//     `yade::IPhys`, `yade::Functor`, `yade::Serializable`, ...);
//   - member offsets: `objdump -d` of built-in code
//     (`Law2_ScGeom_FrictPhys_CundallStrack::go`,
//     `Ip2_FrictMat_FrictMat_FrictPhys::go`, `CreateLaw2_..._CundallStrack`,
//     `FrictPhys::FrictPhys`, `Sphere::Sphere`, `Body::Body`,
//     `Scene::moveToNextTimeStep`), the sizes in their `operator new` calls.
// Each offset is pinned with static_assert below and checked again at run
// time by the self-test in plugin.cpp (values set from Python, read in C++).
//
// Virtual functions are declared without bodies so that they bind to YADE's
// exported definitions; the link uses -Wl,--no-undefined to catch a
// declaration that has no definition in libyade/libpkg_common/libpkg_dem.
#ifndef DEMCONTACT_YADE_ABI_HPP
#define DEMCONTACT_YADE_ABI_HPP

#if !defined(EIGEN_DONT_VECTORIZE) || !defined(EIGEN_DONT_ALIGN)
#error "YADE 2023.02a was built with EIGEN_DONT_VECTORIZE and EIGEN_DONT_ALIGN: define both"
#endif

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <boost/enable_shared_from_this.hpp>
#include <boost/mpl/at.hpp>
#include <boost/mpl/vector.hpp>
#include <boost/mpl/void.hpp>
#include <boost/python.hpp>
#include <boost/shared_ptr.hpp>
#include <cstddef>
#include <string>
#include <vector>

namespace yade {

// yade-double: Real is double (config.highPrecisionBits == 64).
using Real = double;
using Vector3r = Eigen::Matrix<double, 3, 1>;
using Vector3i = Eigen::Matrix<int, 3, 1>;
using Quaternionr = Eigen::Quaternion<double>;
using Matrix3r = Eigen::Matrix<double, 3, 3>;  // column-major, as YADE's
static_assert(sizeof(Vector3r) == 24, "unaligned Eigen Vector3r");
static_assert(sizeof(Matrix3r) == 72, "unaligned Eigen Matrix3r");
static_assert(sizeof(Quaternionr) == 32, "unaligned Eigen Quaternion");

class Scene;
class TimingDeltas;
class Interaction;

// ---- Factorable / Serializable ------------------------------------------
// vtable: ~D1 ~D0 getBaseClassName getBaseClassNumber getClassName
class Factorable : public boost::enable_shared_from_this<Factorable> {
 public:
  Factorable() {}
  virtual ~Factorable();
  virtual std::string getBaseClassName(unsigned int i = 0) const;
  virtual int getBaseClassNumber() const;
  virtual std::string getClassName() const;
};

// + pySetAttr pyDict pyDictCustom callPostLoad checkPyClassRegistersItself
//   pyRegisterClass pyHandleCustomCtorArgs (slots 5..11)
class Serializable : public Factorable {
 public:
  Serializable() {}
  ~Serializable() override;
  std::string getBaseClassName(unsigned int i = 0) const override;
  int getBaseClassNumber() const override;
  std::string getClassName() const override;
  virtual void pySetAttr(const std::string& key, const boost::python::object& value);
  virtual boost::python::dict pyDict() const;
  virtual boost::python::dict pyDictCustom() const;
  virtual void callPostLoad();
  virtual void checkPyClassRegistersItself(const std::string& thisClassName) const;
  virtual void pyRegisterClass(boost::python::object scope);
  virtual void pyHandleCustomCtorArgs(boost::python::tuple& args, boost::python::dict& kw);
};
static_assert(sizeof(Serializable) == 0x18, "Serializable: vptr + weak_ptr");

// Secondary base of IPhys, IGeom, Material, State, Shape. Its vtable order
// (from the non-virtual thunks in `vtable for yade::IPhys`, slots 19..25):
// increment..., modifyClassIndex, ~D1, ~D0, getClassIndex,
// getBaseClassIndex, getMaxCurrentlyUsedClassIndexOfKin. Return types:
// `const int&` (the functions return the address of a static).
class Indexable {
 public:
  Indexable() {}
  virtual void incrementMaxCurrentlyUsedClassIndexOfKin() = 0;
  virtual int& modifyClassIndex() = 0;
  virtual ~Indexable() {}
  virtual const int& getClassIndex() const = 0;
  virtual const int& getBaseClassIndex(int depth) const = 0;
  virtual const int& getMaxCurrentlyUsedClassIndexOfKin() const = 0;

 protected:
  // What YADE's createIndex() does (seen inlined in FrictPhys::FrictPhys).
  void createIndex() {
    int& index = modifyClassIndex();
    if (index == -1) {
      index = getMaxCurrentlyUsedClassIndexOfKin() + 1;
      incrementMaxCurrentlyUsedClassIndexOfKin();
    }
  }
};

// ---- Functors -----------------------------------------------------------
// Layout from CreateLaw2_ScGeom_FrictPhys_CundallStrack: timingDeltas at
// 0x18, scene at 0x28, label (std::string) at 0x30, sizeof 0x50.
class Functor : public Serializable {
 public:
  Functor() : scene(nullptr) {}
  ~Functor() override;
  std::string getBaseClassName(unsigned int i = 0) const override;
  int getBaseClassNumber() const override;
  std::string getClassName() const override;
  void pySetAttr(const std::string& key, const boost::python::object& value) override;
  boost::python::dict pyDict() const override;
  void callPostLoad() override;
  void pyRegisterClass(boost::python::object scope) override;
  virtual std::vector<std::string> getFunctorTypes() const;

  boost::shared_ptr<TimingDeltas> timingDeltas;
  Scene* scene;
  std::string label;
};

// vtable: ~D1 ~D0 checkOrder go(1..3 args, +1..4 void_) goReverse(same).
template <class R, class TList>
class FunctorWrapper {
 public:
  using A1 = typename boost::mpl::at_c<TList, 0>::type;
  using A2 = typename boost::mpl::at_c<TList, 1>::type;
  using A3 = typename boost::mpl::at_c<TList, 2>::type;
  using V = boost::mpl::void_;
  FunctorWrapper() {}
  virtual ~FunctorWrapper() {}
  virtual std::string checkOrder() const;
  virtual R go(A1);
  virtual R go(A1, A2);
  virtual R go(A1, A2, A3);
  virtual R go(A1, A2, A3, V);
  virtual R go(A1, A2, A3, V, V);
  virtual R go(A1, A2, A3, V, V, V);
  virtual R go(A1, A2, A3, V, V, V, V);
  virtual R goReverse(A1);
  virtual R goReverse(A1, A2);
  virtual R goReverse(A1, A2, A3);
  virtual R goReverse(A1, A2, A3, V);
  virtual R goReverse(A1, A2, A3, V, V);
  virtual R goReverse(A1, A2, A3, V, V, V);
  virtual R goReverse(A1, A2, A3, V, V, V, V);
};

// + getFunctorTypes (override), get2DFunctorType1, get2DFunctorType2.
template <class D1, class D2, class R, class TList>
class Functor2D : public Functor, public FunctorWrapper<R, TList> {
 public:
  Functor2D() {}
  ~Functor2D() override {}
  std::vector<std::string> getFunctorTypes() const override;
  virtual std::string get2DFunctorType1() const;
  virtual std::string get2DFunctorType2() const;
};

class IGeom;
class IPhys;
class Material;

using LawArgs = boost::mpl::vector<boost::shared_ptr<IGeom>&, boost::shared_ptr<IPhys>&, Interaction*>;
using IPhysArgs = boost::mpl::vector<const boost::shared_ptr<Material>&, const boost::shared_ptr<Material>&,
                                     const boost::shared_ptr<Interaction>&>;

class LawFunctor : public Functor2D<IGeom, IPhys, bool, LawArgs> {
 public:
  LawFunctor() {}
  ~LawFunctor() override;  // exported (T): the key function
  std::string getBaseClassName(unsigned int i = 0) const override;
  int getBaseClassNumber() const override;
  std::string getClassName() const override;
  void pySetAttr(const std::string& key, const boost::python::object& value) override;
  boost::python::dict pyDict() const override;
  void callPostLoad() override;
  void pyRegisterClass(boost::python::object scope) override;
};
static_assert(sizeof(LawFunctor) == 0x58, "LawFunctor size (Functor 0x50 + FunctorWrapper vptr)");

class IPhysFunctor : public Functor2D<Material, Material, void, IPhysArgs> {
 public:
  IPhysFunctor() {}
  ~IPhysFunctor() override;  // exported (T)
  std::string getBaseClassName(unsigned int i = 0) const override;
  int getBaseClassNumber() const override;
  std::string getClassName() const override;
  void pySetAttr(const std::string& key, const boost::python::object& value) override;
  boost::python::dict pyDict() const override;
  void callPostLoad() override;
  void pyRegisterClass(boost::python::object scope) override;
};
static_assert(sizeof(IPhysFunctor) == 0x58, "IPhysFunctor size");

// Classes with an index (IPhys, IGeom, Material, State, Shape) all declare,
// after Serializable's slots: modifyClassIndex getClassIndex
// getBaseClassIndex getMaxCurrentlyUsedClassIndexOfKin increment...
#define DCY_INDEXABLE_DECL                                                  \
  std::string getBaseClassName(unsigned int i = 0) const override;          \
  int getBaseClassNumber() const override;                                  \
  std::string getClassName() const override;                                \
  void pySetAttr(const std::string& key, const boost::python::object& value) override; \
  boost::python::dict pyDict() const override;                              \
  void callPostLoad() override;                                             \
  void pyRegisterClass(boost::python::object scope) override;               \
  int& modifyClassIndex() override;                                         \
  const int& getClassIndex() const override;                                \
  const int& getBaseClassIndex(int depth) const override;

#define DCY_INDEX_COUNTER_DECL                                              \
  const int& getMaxCurrentlyUsedClassIndexOfKin() const override;           \
  void incrementMaxCurrentlyUsedClassIndexOfKin() override;

// ---- interaction physics ---------------------------------------------------
class IPhys : public Serializable, public Indexable {
 public:
  ~IPhys() override;
  DCY_INDEXABLE_DECL
  DCY_INDEX_COUNTER_DECL
};

class NormPhys : public IPhys {
 public:
  NormPhys();  // exported (W)
  ~NormPhys() override;
  DCY_INDEXABLE_DECL
  Real kn;
  Vector3r normalForce;
};

class NormShearPhys : public NormPhys {
 public:
  NormShearPhys();  // exported (W)
  ~NormShearPhys() override;
  DCY_INDEXABLE_DECL
  Real ks;
  Vector3r shearForce;
};

class FrictPhys : public NormShearPhys {
 public:
  FrictPhys();  // exported (W); sets tangensOfFrictionAngle = NaN
  ~FrictPhys() override;
  DCY_INDEXABLE_DECL
  Real tangensOfFrictionAngle;
};

// ---- interaction geometry --------------------------------------------------
class IGeom : public Serializable, public Indexable {
 public:
  ~IGeom() override;
  DCY_INDEXABLE_DECL
  DCY_INDEX_COUNTER_DECL
};

class GenericSpheresContact : public IGeom {
 public:
  ~GenericSpheresContact() override;
  DCY_INDEXABLE_DECL
  Vector3r normal;        // unit, from body 1 towards body 2
  Vector3r contactPoint;
  Real refR1, refR2;
};

class Body;
class State;

class ScGeom : public GenericSpheresContact {
 public:
  ~ScGeom() override;
  DCY_INDEXABLE_DECL
  char pad_[0xa0 - 0x60];
  Real penetrationDepth;  // R1 + R2 - distance
  Vector3r shearInc;
};

// ---- materials ---------------------------------------------------------------
class Material : public Serializable, public Indexable {
 public:
  ~Material() override;
  std::string getBaseClassName(unsigned int i = 0) const override;
  int getBaseClassNumber() const override;
  std::string getClassName() const override;
  void pySetAttr(const std::string& key, const boost::python::object& value) override;
  boost::python::dict pyDict() const override;
  void callPostLoad() override;
  void pyRegisterClass(boost::python::object scope) override;
  virtual boost::shared_ptr<State> newAssocState() const;
  virtual bool stateTypeOk(State*) const;
  int& modifyClassIndex() override;
  const int& getClassIndex() const override;
  const int& getBaseClassIndex(int depth) const override;
  DCY_INDEX_COUNTER_DECL
  int id;
  std::string label;
  Real density;
};

class ElastMat : public Material {
 public:
  ~ElastMat() override;
  DCY_INDEXABLE_DECL
  Real young;
  Real poisson;
};

class FrictMat : public ElastMat {
 public:
  FrictMat();  // exported (W)
  ~FrictMat() override;
  DCY_INDEXABLE_DECL
  Real frictionAngle;  // [rad]
};

// ViscElMat (libpkg_dem; YADE's linear viscoelastic material): its own
// attributes follow FrictMat's, in declaration order, as
// ViscElMat::ViscElMat() initialises them: tc, en, et, kn, cn, ks, cs (NaN)
// at 0x68..0x98, mR (0) at 0xa0, lubrication (false) at 0xa8, viscoDyn and
// roughnessScale (1e-3) at 0xb0, 0xb8, mRtype (1) at 0xc0; operator
// new(0xc8) in CreateViscElMat. Only tc, en, et are read (dynamic_cast
// through YADE's exported typeinfo; never constructed here).
class ViscElMat : public FrictMat {
 public:
  ~ViscElMat() override;
  DCY_INDEXABLE_DECL
  Real tc;  // contact time [s] (NaN: not given)
  Real en;  // normal restitution (NaN: not given)
  Real et;  // tangential restitution (NaN: not given)
  Real kn, cn, ks, cs, mR;
  bool lubrication;
  Real viscoDyn, roughnessScale;
  unsigned int mRtype;
};

// MatchMaker (libpkg_common): a per-material-pair value. Only called here
// (and held through the shared_ptr Python gave); its attributes are read
// and written through Python.
class MatchMaker : public Serializable {
 public:
  ~MatchMaker() override;
  // exported (T): the value of its `matches` for material ids id1, id2 (in
  // either order), else `algo` on val1, val2; throws std::invalid_argument
  // (Python's ValueError) when there is no match and algo needs the values
  // but one is NaN. Const and read-only: YADE's Ip2 functors call it from
  // the OpenMP interaction loop.
  Real operator()(int id1, int id2, Real val1, Real val2) const;
};

// ---- bodies: opaque, accessed through pinned offsets -----------------------
class Shape : public Serializable, public Indexable {
 public:
  ~Shape() override;
  DCY_INDEXABLE_DECL
  DCY_INDEX_COUNTER_DECL
};

class Sphere : public Shape {
 public:
  ~Sphere() override;
  DCY_INDEXABLE_DECL
};

class State : public Serializable, public Indexable {
 public:
  ~State() override;
  DCY_INDEXABLE_DECL
  DCY_INDEX_COUNTER_DECL
};

class Body : public Serializable {
 public:
  ~Body() override;
  std::string getBaseClassName(unsigned int i = 0) const override;
  int getBaseClassNumber() const override;
  std::string getClassName() const override;
  void pySetAttr(const std::string& key, const boost::python::object& value) override;
  boost::python::dict pyDict() const override;
  void callPostLoad() override;
  void pyRegisterClass(boost::python::object scope) override;
  virtual void userForcedDisplacementRedrawHook();
  // exported (W): state->blockedDOFs != DOF_ALL (objdump: cmpl $0x3f,0x130(state))
  bool isDynamic() const;
  // exported (T)
  static const boost::shared_ptr<Body>& byId(int id, Scene* scene);
};

class Interaction : public Serializable {
 public:
  ~Interaction() override;
};

class ForceContainer {
 public:
  // exported (T); thread-safe (per-thread buffers under OpenMP)
  void addForce(int id, const Vector3r& f);
  void addTorque(int id, const Vector3r& t);
};

class Scene : public Serializable {
 public:
  ~Scene() override;
};

// The periodic cell (Scene::cell): opaque, accessed through pinned offsets.
class Cell : public Serializable {
 public:
  ~Cell() override;
};

class ClassFactory {
 public:
  bool registerFactorable(std::string name, Factorable* (*create)(), boost::shared_ptr<Factorable> (*createShared)(),
                          void* (*createPureCustom)());
  void registerPluginClasses(const char* fileAndClasses[]);
};

// ---- offsets of opaque classes (bytes) ---------------------------------------
namespace abi {
// Interaction (Law2_ScGeom_FrictPhys_CundallStrack::go, Ip2_..._FrictPhys::go)
constexpr std::size_t interaction_id1 = 0x58, interaction_id2 = 0x5c;
constexpr std::size_t interaction_geom = 0x70, interaction_phys = 0x80;
// Interaction::cellDist (Vector3i: the period of body 2's image; ScGeom::
// getIncidentVel_py converts the ints at 0x90, 0x94, 0x98)
constexpr std::size_t interaction_cell_dist = 0x90;
// Body (Body::Body, CundallStrack::go)
constexpr std::size_t body_id = 0x18, body_material = 0x28, body_state = 0x38, body_shape = 0x48;
// State (CundallStrack::go reads se3.position at 0x58)
constexpr std::size_t state_pos = 0x58, state_vel = 0x90, state_mass = 0xa8, state_angvel = 0xb0;
// Sphere (Sphere::Sphere: radius initialised to NaN at 0x60)
constexpr std::size_t sphere_radius = 0x60;
// Scene (Scene::moveToNextTimeStep, CundallStrack::go)
constexpr std::size_t scene_forces = 0x20, scene_dt = 0x1b8, scene_iter = 0x1c0, scene_is_periodic = 0x1f0;
// Scene::stopAtIter (SimulationFlow::singleAction: after moveToNextTimeStep,
// stopAtIter > 0 && iter == stopAtIter ends the run)
constexpr std::size_t scene_stop_at_iter = 0x1e0;
// Scene::cell (shared_ptr<Cell>; getIncidentVel_py loads it at 0x2b0 when
// isPeriodic)
constexpr std::size_t scene_cell = 0x2b0;
// Cell (getIncidentVel_py, inlined intrShiftPos/intrShiftVel): the shift of
// body 2's image hSize * cellDist (hSize at 0x2e0) and its velocity
// _vGradTimesPrevH * cellDist (the private velGrad * prevHSize of the last
// Cell::integrateAndUpdate, at 0xa8, after _invTrsf 0x18 and _trsfInc 0x60);
// prevHSize and velGrad follow hSize in declaration order (0x328, 0x370).
constexpr std::size_t cell_vgrad_prev_hsize = 0xa8, cell_hsize = 0x2e0, cell_prev_hsize = 0x328,
                      cell_vel_grad = 0x370;

template <class T>
inline T& at(const void* base, std::size_t offset) {
  return *reinterpret_cast<T*>(reinterpret_cast<char*>(const_cast<void*>(base)) + offset);
}
}  // namespace abi

// Pinned layouts of the declared classes (offsetof on these non-standard-
// layout classes is supported by GCC; the warning is disabled around it).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winvalid-offsetof"
static_assert(offsetof(Functor, timingDeltas) == 0x18, "Functor::timingDeltas");
static_assert(offsetof(Functor, scene) == 0x28, "Functor::scene (hosts.md: +40)");
static_assert(offsetof(Functor, label) == 0x30, "Functor::label");
static_assert(sizeof(Functor) == 0x50, "Functor size");
static_assert(offsetof(NormPhys, kn) == 0x20, "NormPhys::kn");
static_assert(offsetof(NormPhys, normalForce) == 0x28, "NormPhys::normalForce");
static_assert(offsetof(NormShearPhys, ks) == 0x40, "NormShearPhys::ks");
static_assert(offsetof(NormShearPhys, shearForce) == 0x48, "NormShearPhys::shearForce");
static_assert(offsetof(FrictPhys, tangensOfFrictionAngle) == 0x60, "FrictPhys::tangensOfFrictionAngle");
static_assert(sizeof(FrictPhys) == 0x68, "FrictPhys size (operator new(0x68) in Ip2_FrictMat_FrictMat_FrictPhys::go)");
static_assert(offsetof(GenericSpheresContact, normal) == 0x20, "normal");
static_assert(offsetof(GenericSpheresContact, contactPoint) == 0x38, "contactPoint");
static_assert(offsetof(GenericSpheresContact, refR1) == 0x50, "refR1");
static_assert(offsetof(GenericSpheresContact, refR2) == 0x58, "refR2");
static_assert(offsetof(ScGeom, penetrationDepth) == 0xa0, "ScGeom::penetrationDepth");
static_assert(offsetof(ScGeom, shearInc) == 0xa8, "ScGeom::shearInc");
static_assert(offsetof(Material, id) == 0x20, "Material::id");
static_assert(offsetof(Material, density) == 0x48, "Material::density");
static_assert(offsetof(ElastMat, young) == 0x50, "ElastMat::young");
static_assert(offsetof(ElastMat, poisson) == 0x58, "ElastMat::poisson");
static_assert(offsetof(FrictMat, frictionAngle) == 0x60, "FrictMat::frictionAngle");
static_assert(sizeof(FrictMat) == 0x68, "FrictMat size (operator new(0x68) in CreateFrictMat)");
static_assert(offsetof(ViscElMat, tc) == 0x68, "ViscElMat::tc");
static_assert(offsetof(ViscElMat, en) == 0x70, "ViscElMat::en");
static_assert(offsetof(ViscElMat, et) == 0x78, "ViscElMat::et");
static_assert(offsetof(ViscElMat, mRtype) == 0xc0, "ViscElMat::mRtype");
static_assert(sizeof(ViscElMat) == 0xc8, "ViscElMat size (operator new(0xc8) in CreateViscElMat)");
#pragma GCC diagnostic pop

}  // namespace yade

// Global (not in namespace yade): exported Singleton<yade::ClassFactory>::instance().
template <class T>
class Singleton {
 public:
  static T& instance();
};

#endif  // DEMCONTACT_YADE_ABI_HPP
