"""Symbolic derivation of the coupled flap-lag-torsion equations (Hamilton's principle).

Run ``python -m rotorlab.equations.derivation`` to regenerate
:mod:`rotorlab.equations._generated` (the test suite fails when the committed module is stale
with respect to this derivation).  Needs sympy (a test extra); nothing at run time imports
this module.

The derivation, in brief (``docs/theory/equations.md`` gives it term by term)
---------------------------------------------------------------------------------
Nondimensional: Omega = 1, R = 1, m0 = 1, time psi; ``x0`` is the distance along the
undeformed (preconed) elastic axis from the blade root, which sits at the hub offset e1.

* Frames.  Blade frame (i along the preconed feathering axis, j in the direction of
  rotation = toward the leading edge, k up), rotating with Omega = sin(beta_p) i +
  cos(beta_p) k.  The root is at e1 (cos beta_p, 0, -sin beta_p).
* Kinematics.  The elastic axis point is r = (e1 cos beta_p + x0 + u, v, w - e1 sin beta_p)
  (w flap up, v lag toward the leading edge, u the axial displacement).  The cross-section
  frame (e_x, e_eta, e_zeta) follows from the rotation sequence: lag angle zeta about k,
  flap angle beta about the new -j axis, then the pitch theta_1 = theta_G + phi about the new
  x axis, with the inextensibility relations sin(beta) = w', cos(beta) sin(zeta) = v'
  (Hodges & Dowell 1974).  e_eta0, e_zeta0 are the frame before the pitch rotation.
* Axial displacement.  The tension centre line (offset X_II ahead of the elastic axis) is
  inextensible: u' = -(v'^2 + w'^2)/2 + X_II kappa_zeta, a non-local field
  u(x0) = int_0^x0 u' ds (kappa_zeta the chordwise bending curvature).
* Kinetic energy of rigid cross-sections, T = 1/2 [m |V|^2 + 2 m X_I V . D e_eta +
  I_m2 |D e_eta|^2 + I_m3 |D e_zeta|^2] with V = r_t + Omega x r and D e = e_t + Omega x e
  (principal mass axes, mass centre on the chord).
* Strain energy, U = 1/2 [EI_2 kappa_zeta^2 + EI_3 kappa_eta^2 + (GJ + k_A^2 T) kappa_x^2],
  with the bending curvatures of the elastic axis resolved on principal axes turned through
  R_C theta_G + phi (R_C the elastic coupling constant) and kappa_x = phi' + zeta' sin(beta)
  the elastic twist rate (the structural terms of the pretwist rate theta_B' are omitted, as
  in the seed paper's Eq. B-4).
* Ordering.  A bookkeeping parameter eps counts the deflections: w, v, phi and their
  derivatives are O(eps); u is O(eps^2); the tension-centre offset X_II is O(eps) (so
  X_II kappa is O(eps^2) like the foreshortening); every other parameter, the pitch theta_G
  (its trigonometric functions kept exactly), the precone and the hub offset are exact
  coefficients.  The Lagrangian density is truncated at O(eps^3), so the equations keep
  every linear and quadratic term in the deflections.
* Variation.  For each local field f and x0-derivative order k, the coefficient of
  delta f^(k) in the virtual work density is E_{f,k} = dL/df_k - d/dpsi dL/d(f_k)_t; Galerkin's
  method uses delta f^(k) = (mode shape)^(k) directly (no integration by parts).  The
  non-local field u contributes int N(x0) delta u'(x0) dx0 with N(x0) = int_x0^l E_u ds (its
  zeroth-order part is the centrifugal tension T).
* Aerodynamics.  The kinematics the :class:`~rotorlab.aero.base.Aerodynamics` model sees:
  the air velocity relative to the hub (mu cos psi, -mu sin psi, -lambda) in the hub
  rotating frame, minus the elastic-axis velocity V, resolved on e_x (U_R), -e_eta0 (U_T) and
  -e_zeta0 (U_P), to second order in the deflections (the O(eps^2) axial displacement u is
  left out of the velocities, as in the seed).  The loads do virtual work through the force
  p_y e_eta0 + p_z e_zeta0 on (delta v, delta w) (its radial component is left out of the
  axial equilibrium, as the seed's T_x + p_xI = 0) and the moment q_x about e_x on the
  virtual rotation of the section about e_x.

References
----------
D. H. Hodges and E. H. Dowell, "Nonlinear equations of motion for the elastic bending and
torsion of twisted nonuniform rotor blades", NASA TN D-7818, 1974.
Seed paper, section 2, Appendix B (the structure of the equations); docs/theory/equations.md
compares every term with its legible parts.
"""

from __future__ import annotations

from pathlib import Path

import sympy as sp

from rotorlab.equations.hoisting import set_up_kinematics_code

# ---------------------------------------------------------------------------------------
# symbols
# ---------------------------------------------------------------------------------------
#: local fields and the x0-derivative orders their jets need
FIELDS = {"w": 2, "v": 2, "p": 1}  # p = phi, the elastic twist
#: the test jets (field, x0-derivative order) of the weak form
TEST_JETS = [("w", 0), ("w", 1), ("w", 2), ("v", 0), ("v", 1), ("v", 2), ("p", 0), ("p", 1)]


def jet(f: str, k: int, t: int) -> sp.Symbol:
    """The symbol of d^t/dpsi^t d^k/dx0^k of field f."""
    return sp.Symbol(f"{f}_{k}_{t}")


#: every local jet (field, k, t) with t = 0, 1, 2
JETS = [(f, k, t) for f, kmax in FIELDS.items() for k in range(kmax + 1) for t in range(3)]
JET_SYMBOLS = [jet(*j) for j in JETS]
#: the non-local fields: U2 (order eps^2 part of u) and U3 (order eps^3 part), and rates
NONLOCAL = ["U2_0", "U2_1", "U3_0", "U3_1"]
NONLOCAL_SYMBOLS = [sp.Symbol(n) for n in NONLOCAL]

# sectional parameters (functions of x0 at run time) and constants
PARAMS = [
    "m",
    "EI2",
    "EI3",
    "GJ",
    "kA2T",
    "Im2",
    "Im3",
    "XI",
    "XII",
    "x0",
    "e1",
    "sb",
    "cb",
    "cB",
    "sB",
    "cBr",
    "sBr",
]
P = {name: sp.Symbol(name) for name in PARAMS}
RC = sp.Symbol("RC")
#: rotor speed over the nominal speed the equations are nondimensionalised with (1 in every
#: analysis; 0 gives the non-rotating beam for the invariance tests)
SPIN = sp.Symbol("spin")
# time functions: cos/sin of the control pitch theta_c(psi), of R_C theta_c, and its rates
TIME = ["cc", "sc", "ccr", "scr", "thd", "thdd"]
TF = {name: sp.Symbol(name) for name in TIME}
# the trigonometric functions of the full pitch theta_G = theta_B(x0) + theta_c(psi)
Ct, St, Cr, Sr = sp.symbols("Ct St Cr Sr")
THD, THDD = TF["thd"], TF["thdd"]

# aerodynamic kinematics inputs
MU, SPSI, CPSI, LAM = sp.symbols("mu spsi cpsi lam")

EPS_ORDER = 3  # Lagrangian truncation order


def d_t(expr: sp.Expr, extra: tuple = ()) -> sp.Expr:
    """d/dpsi of an expression of jets, non-local fields and the pitch functions.

    ``extra``: further (symbol, its psi-derivative) pairs, e.g. the hub-motion jets of
    :mod:`rotorlab.equations.hub_derivation` (a symbol with no pair must not carry a rate).
    """
    out = sp.Integer(0)
    for s, ds in extra:
        if ds is None:
            if expr.has(s):
                raise ValueError(f"time derivative of {s} needed")
        elif expr.has(s):
            out += sp.diff(expr, s) * ds
    for f, k, t in JETS:
        s = jet(f, k, t)
        if t < 2 and expr.has(s):
            out += sp.diff(expr, s) * jet(f, k, t + 1)
        elif t == 2 and expr.has(s):
            raise ValueError(f"third time derivative of {s} needed")
    for base in ("U2", "U3"):
        s0, s1 = sp.Symbol(f"{base}_0"), sp.Symbol(f"{base}_1")
        if expr.has(s0):
            out += sp.diff(expr, s0) * s1
        if expr.has(s1):
            out += sp.diff(expr, s1) * sp.Symbol(f"{base}_2")
    out += sp.diff(expr, Ct) * (-St * THD) + sp.diff(expr, St) * (Ct * THD)
    out += sp.diff(expr, Cr) * (-Sr * RC * THD) + sp.diff(expr, Sr) * (Cr * RC * THD)
    out += sp.diff(expr, THD) * THDD
    if expr.has(THDD):
        raise ValueError("third derivative of the pitch needed")
    return out


def d_x(expr: sp.Expr) -> sp.Expr:
    """d/dx0 acting on the jets only (the pitch is held constant along the span: the
    pretwist-rate structural terms are omitted by choice, see the module docstring)."""
    out = sp.Integer(0)
    for f, kmax in FIELDS.items():
        for k in range(kmax + 1):
            for t in range(3):
                s = jet(f, k, t)
                if expr.has(s):
                    if k == kmax:
                        raise ValueError(f"x0-derivative of {s} beyond the kept jets")
                    out += sp.diff(expr, s) * jet(f, k + 1, t)
    return out


# ---------------------------------------------------------------------------------------
# truncated power series in the bookkeeping parameter eps
# ---------------------------------------------------------------------------------------
class EPoly:
    """sum_n c[n] eps^n truncated at ``order`` (coefficients expanded sympy expressions)."""

    def __init__(self, coeffs, order: int = EPS_ORDER) -> None:
        c = [sp.expand(sp.sympify(v)) for v in coeffs][: order + 1]
        self.c = c + [sp.Integer(0)] * (order + 1 - len(c))
        self.order = order

    @classmethod
    def const(cls, v) -> EPoly:
        return cls([v])

    def __add__(self, other) -> EPoly:
        o = other if isinstance(other, EPoly) else EPoly.const(other)
        return EPoly([a + b for a, b in zip(self.c, o.c, strict=True)])

    __radd__ = __add__

    def __neg__(self) -> EPoly:
        return EPoly([-a for a in self.c])

    def __sub__(self, other) -> EPoly:
        return self + (-(other if isinstance(other, EPoly) else EPoly.const(other)))

    def __rsub__(self, other) -> EPoly:
        return EPoly.const(other) - self

    def __mul__(self, other) -> EPoly:
        if not isinstance(other, EPoly):
            return EPoly([a * other for a in self.c])
        n = self.order
        out = [sp.Integer(0)] * (n + 1)
        for i, a in enumerate(self.c):
            if a == 0:
                continue
            for j, b in enumerate(other.c[: n + 1 - i]):
                if b != 0:
                    out[i + j] += a * b
        return EPoly(out)

    __rmul__ = __mul__

    def map(self, fn) -> EPoly:
        return EPoly([fn(a) for a in self.c])

    def total(self, up_to: int | None = None) -> sp.Expr:
        n = self.order if up_to is None else up_to
        return sp.expand(sum(self.c[: n + 1], sp.Integer(0)))


def sqrt1m(x: EPoly) -> EPoly:
    """sqrt(1 - x) for x = O(eps^2): 1 - x/2 - x^2/8 (enough to eps^3)."""
    return 1 - x * sp.Rational(1, 2) - x * x * sp.Rational(1, 8)


def dot(a, b) -> EPoly:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def vmap(vec, fn):
    return [c.map(fn) for c in vec]


def e1(sym) -> EPoly:
    """An O(eps) quantity."""
    return EPoly([0, sym])


# ---------------------------------------------------------------------------------------
# the model
# ---------------------------------------------------------------------------------------
def kinematics():
    """Frames, positions and velocities as eps-series (see module docstring)."""
    w0, v0, p0 = jet("w", 0, 0), jet("v", 0, 0), jet("p", 0, 0)
    w1, v1 = jet("w", 1, 0), jet("v", 1, 0)
    sbeta = e1(w1)
    cbeta = sqrt1m(sbeta * sbeta)
    # sin(zeta) = v1 / cos(beta) = v1 (1 + w1^2/2 + ...)
    szeta = e1(v1) * (1 + EPoly([0, 0, w1**2 / 2]))
    czeta = sqrt1m(szeta * szeta)
    e_x = [cbeta * czeta, cbeta * szeta, sbeta]
    e_eta0 = [-szeta, czeta, EPoly.const(0)]
    e_zeta0 = [-sbeta * czeta, -sbeta * szeta, cbeta]
    # trig of theta_1 = theta_G + eps phi, and of theta_s = R_C theta_G + eps phi
    cphi = EPoly([1, 0, -(p0**2) / 2, 0])
    sphi = EPoly([0, p0, 0, -(p0**3) / 6])
    c1 = cphi * Ct - sphi * St
    s1 = cphi * St + sphi * Ct
    cs = cphi * Cr - sphi * Sr
    ss = cphi * Sr + sphi * Cr
    e_eta = [c1 * a + s1 * b for a, b in zip(e_eta0, e_zeta0, strict=True)]
    e_zeta = [-s1 * a + c1 * b for a, b in zip(e_eta0, e_zeta0, strict=True)]
    return dict(
        e_x=e_x,
        e_eta0=e_eta0,
        e_zeta0=e_zeta0,
        e_eta=e_eta,
        e_zeta=e_zeta,
        cs=cs,
        ss=ss,
        w0=w0,
        v0=v0,
    )


def curvatures(k):
    """Bending curvatures on the structural principal axes and the elastic twist rate."""
    dex = vmap(k["e_x"], d_x)
    ky0 = dot(dex, k["e_eta0"])  # chordwise (in-plane) curvature before the pitch rotation
    kz0 = -dot(dex, k["e_zeta0"])
    kappa_zeta = k["cs"] * ky0 - k["ss"] * kz0  # about e_zeta: chordwise bending (EI_2)
    kappa_eta = k["ss"] * ky0 + k["cs"] * kz0  # about e_eta: flapwise bending (EI_3)
    kappa_x = dot(vmap(k["e_eta"], d_x), k["e_zeta"])
    return kappa_zeta, kappa_eta, kappa_x


def lagrangian(hub=None):
    """The Lagrangian density T - U as an eps-series, and u' (for the non-local field).

    ``hub``: the motion of the blade frame when the hub moves
    (:func:`rotorlab.equations.hub_derivation.hub_motion`): ``hub["rate"]``, its angular
    velocity beyond the spin, and ``hub["velocity"]``, the hub's velocity, both in blade-frame
    components; the strain energy does not change (it is relative to the blade frame).
    """
    k = kinematics()
    m, XI = P["m"], P["XI"]
    sb, cb, x0, e1_ = P["sb"], P["cb"], P["x0"], P["e1"]
    XII = P["XII"]
    kz, ke, kx = curvatures(k)
    # u = eps^2 U2 + eps^3 U3 (X_II counted O(eps))
    u = EPoly([0, 0, sp.Symbol("U2_0"), sp.Symbol("U3_0")])
    r = [e1_ * cb + x0 + u, e1(k["v0"]), e1(k["w0"]) - e1_ * sb]
    omega, shift, dt = _frame(hub)

    def rate(vec):
        return [a + b for a, b in zip(vmap(vec, dt), cross(omega, vec), strict=True)]

    V = [a + b for a, b in zip(rate(r), shift, strict=True)]
    De_eta = rate(k["e_eta"])
    De_zeta = rate(k["e_zeta"])
    T = (
        dot(V, V) * (m / 2)
        + dot(V, De_eta) * (m * XI)
        + dot(De_eta, De_eta) * (P["Im2"] / 2)
        + dot(De_zeta, De_zeta) * (P["Im3"] / 2)
    )
    U = kz * kz * (P["EI2"] / 2) + ke * ke * (P["EI3"] / 2) + kx * kx * ((P["GJ"] + P["kA2T"]) / 2)
    L = T - U
    # u' = -(v'^2 + w'^2)/2 + X_II kappa_zeta, with X_II = O(eps): eps^2 and eps^3 parts
    v1, w1 = jet("v", 1, 0), jet("w", 1, 0)
    g2 = -(v1**2 + w1**2) / 2 + XII * kz.c[1]
    g3 = XII * kz.c[2]
    return L, sp.expand(g2), sp.expand(g3), k


def _frame(hub):
    """The blade frame's angular velocity, the hub's velocity (blade-frame components) and
    the time derivative, with the hub at rest (``hub`` None) or moving."""
    sb, cb = P["sb"], P["cb"]
    omega = [EPoly.const(SPIN * sb), EPoly.const(0), EPoly.const(SPIN * cb)]
    if hub is None:
        return omega, [EPoly.const(0)] * 3, d_t
    omega = [a + b for a, b in zip(omega, hub["rate"], strict=True)]

    def dt(expr):
        return d_t(expr, hub["pairs"])

    return omega, hub["velocity"], dt


def aero_kinematics(k, hub=None):
    """U_T, U_P, U_R and the virtual-work projections of the aerodynamic loads.

    ``hub`` (see :func:`lagrangian`) adds the hub's motion to the section velocity and
    ``hub["air"]`` to the air velocity (the free stream seen from the tilted shaft and the
    inflow perturbation), both in blade-frame components.
    """
    sb, cb, x0, e1_ = P["sb"], P["cb"], P["x0"], P["e1"]
    r = [EPoly.const(e1_ * cb + x0), e1(k["v0"]), e1(k["w0"]) - e1_ * sb]
    omega, shift, dt = _frame(hub)
    V = [a + b + c for a, b, c in zip(vmap(r, dt), cross(omega, r), shift, strict=True)]
    # air velocity relative to the hub, hub rotating frame (mu cos psi, -mu sin psi, -lam)
    # resolved in the preconed blade frame
    air = [
        EPoly.const(MU * CPSI * cb - LAM * sb),
        EPoly.const(-MU * SPSI),
        EPoly.const(-MU * CPSI * sb - LAM * cb),
    ]
    if hub is not None:
        air = [a + b for a, b in zip(air, hub["air"], strict=True)]
    W = [a - b for a, b in zip(air, V, strict=True)]
    U_T = -dot(W, k["e_eta0"])
    U_P = -dot(W, k["e_zeta0"])
    U_R = dot(W, k["e_x"])
    F_y = {"p_y": k["e_eta0"][1], "p_z": k["e_zeta0"][1]}
    F_z = {"p_y": k["e_eta0"][2], "p_z": k["e_zeta0"][2]}
    # virtual rotation about e_x: delta theta_1 + (d e_eta0 / d jet . e_zeta0) delta jet
    rot = {}
    for f, kk in TEST_JETS:
        s = jet(f, kk, 0)
        if f == "p" and kk == 0:
            rot[(f, kk)] = EPoly.const(1)
        else:
            de = [EPoly([sp.diff(cc, s) for cc in comp.c]) for comp in k["e_eta0"]]
            rot[(f, kk)] = dot(de, k["e_zeta0"])
    return dict(U_T=U_T, U_P=U_P, U_R=U_R, F_y=F_y, F_z=F_z, rot=rot, r=r)


def weak_form(hub=None):
    """Coefficients of the weak form (virtual work density of T - U), truncated.

    With ``hub`` (see :func:`lagrangian`) the hub-motion coordinates ``hub["tests"]`` get
    their equations too (the generalised hub loads of the blade), and every deflection
    counts the hub's motion as of the deflections' order.
    """
    L, g2, g3, k = lagrangian(hub)
    Lt = L.total()
    _omega, _shift, dt = _frame(hub)
    degrees = None if hub is None else {**_DEGREE, **hub["degrees"]}
    tests = [(f, kk, jet(f, kk, 0), jet(f, kk, 1)) for f, kk in TEST_JETS]
    if hub is not None:
        tests += [(f, 0, hub["symbol"](f, 0), hub["symbol"](f, 1)) for f in hub["tests"]]
    out = {}
    for f, kk, q, qd in tests:
        E = sp.diff(Lt, q) - dt(sp.diff(Lt, qd))
        out[(f, kk)] = truncate(sp.expand(E), 2, degrees)
    U2_0, U2_1, U3_0, U3_1 = NONLOCAL_SYMBOLS
    EU2 = sp.diff(Lt, U2_0) - dt(sp.diff(Lt, U2_1))
    EU3 = sp.diff(Lt, U3_0) - dt(sp.diff(Lt, U3_1))
    return dict(
        E=out,
        EU2=truncate(sp.expand(EU2), 1, degrees),
        EU3=truncate(sp.expand(EU3), 0, degrees),
        g2=g2,
        g3=g3,
        dg2={tj: sp.expand(sp.diff(g2, jet(*tj, 0))) for tj in TEST_JETS},
        dg3={tj: sp.expand(sp.diff(g3, jet(*tj, 0))) for tj in TEST_JETS},
        g2_t=sp.expand(d_t(g2)),
        g2_tt=sp.expand(d_t(d_t(g2))),
        g3_t=sp.expand(d_t(g3)),
        kin=k,
    )


_DEGREE = {s: 1 for s in JET_SYMBOLS}
_DEGREE.update({sp.Symbol("U2_0"): 2, sp.Symbol("U2_1"): 2, sp.Symbol("U2_2"): 2})
_DEGREE.update({sp.Symbol("U3_0"): 3, sp.Symbol("U3_1"): 3})


def degree(term: sp.Expr, degrees: dict | None = None) -> int:
    degrees = _DEGREE if degrees is None else degrees
    d = 0
    for s, p in term.as_powers_dict().items():
        d += degrees.get(s, 0) * int(p) if s in degrees else 0
    return d


def truncate(expr: sp.Expr, max_degree: int, degrees: dict | None = None) -> sp.Expr:
    """Drop the terms of degree > ``max_degree`` in the deflections (X_II counts one;
    ``degrees`` maps further symbols to their degree, default the blade's jets)."""
    terms = sp.Add.make_args(sp.expand(expr))
    keep = []
    for t in terms:
        d = degree(t, degrees) + (1 if t.has(P["XII"]) else 0) * _xii_power(t)
        if d <= max_degree:
            keep.append(t)
    return sp.Add(*keep)


def _xii_power(term: sp.Expr) -> int:
    return int(term.as_powers_dict().get(P["XII"], 0))


# ---------------------------------------------------------------------------------------
# splitting into spatial coefficients x time functions x jet monomials
# ---------------------------------------------------------------------------------------
def separate(expr: sp.Expr, gens: list[sp.Symbol]):
    """Write ``expr`` as sum over (time monomial, jet monomial) of a spatial coefficient.

    The pitch functions of theta_G = theta_B(x0) + theta_c(psi) are split with the addition
    theorems (cB = cos theta_B, cc = cos theta_c ...), so every coefficient depends on x0
    only and every time function on psi only.
    """
    sub = {
        Ct: P["cB"] * TF["cc"] - P["sB"] * TF["sc"],
        St: P["sB"] * TF["cc"] + P["cB"] * TF["sc"],
        Cr: P["cBr"] * TF["ccr"] - P["sBr"] * TF["scr"],
        Sr: P["sBr"] * TF["ccr"] + P["cBr"] * TF["scr"],
    }
    e = sp.expand(expr.xreplace(sub))
    time_syms = [TF[n] for n in TIME]
    poly = sp.Poly(e, *(time_syms + gens)) if e != 0 else None
    out = []
    if poly is None:
        return out
    nt = len(time_syms)
    for monom, coeff in poly.terms():
        tpow, jpow = monom[:nt], monom[nt:]
        jets_ = []
        for g, p in zip(gens, jpow, strict=True):
            jets_ += [str(g)] * int(p)
        out.append((tuple(int(p) for p in tpow), tuple(jets_), sp.expand(coeff)))
    return out


def build_tables(hub=None):
    """Everything the numerical assembly needs, as plain data plus coefficient code.

    With ``hub`` (:func:`rotorlab.equations.hub_derivation.hub_motion`) the tables of the
    blade on a moving hub: its jets ``hub["jets"]`` join the blade's, the hub's equations
    join the test jets, and ``hub["project"]`` gives the virtual-work projections of the
    loads on the hub motion and the rotor outputs (returned as a fifth item).
    """
    wf = weak_form(hub)
    base = JET_SYMBOLS + ([] if hub is None else list(hub["jets"]))
    jet_gens = base + [sp.Symbol(n) for n in ("U2_0", "U2_1", "U2_2", "U3_0", "U3_1")]
    coef_exprs: list[sp.Expr] = []
    index: dict[sp.Expr, int] = {}

    def cidx(c: sp.Expr) -> int:
        if c not in index:
            index[c] = len(coef_exprs)
            coef_exprs.append(c)
        return index[c]

    def table(expr, gens):
        return [(t, j, cidx(c)) for t, j, c in separate(expr, gens)]

    local = {f"{f}{kk}": table(E, jet_gens) for (f, kk), E in wf["E"].items()}
    tables = dict(
        local=local,
        EU2=table(wf["EU2"], base),
        EU3=table(wf["EU3"], base),
        g2=table(wf["g2"], base),
        g2_t=table(wf["g2_t"], base),
        g2_tt=table(wf["g2_tt"], base),
        g3=table(wf["g3"], base),
        g3_t=table(wf["g3_t"], base),
        dg2={f"{f}{kk}": table(e, base) for (f, kk), e in wf["dg2"].items()},
        dg3={f"{f}{kk}": table(e, base) for (f, kk), e in wf["dg3"].items()},
    )
    ak = aero_kinematics(wf["kin"], hub)
    aero = {
        "U_T": ak["U_T"].total(2),
        "U_P": ak["U_P"].total(2),
        "U_R": ak["U_R"].total(2),
    }
    proj = {}
    for f, kk in TEST_JETS:
        name = f"{f}{kk}"
        terms = {}
        if (f, kk) == ("v", 0):
            terms["p_y"] = ak["F_y"]["p_y"].total(2)
            terms["p_z"] = ak["F_y"]["p_z"].total(2)
        if (f, kk) == ("w", 0):
            terms["p_y"] = ak["F_z"]["p_y"].total(2)
            terms["p_z"] = ak["F_z"]["p_z"].total(2)
        rot = ak["rot"][(f, kk)].total(2)
        if rot != 0:
            terms["q_x"] = rot
        terms = {k_: v for k_, v in terms.items() if sp.expand(v) != 0}
        if terms:
            proj[name] = terms
    if hub is None:
        return tables, coef_exprs, aero, proj
    extra_aero, hub_proj, outputs = hub["project"](ak, wf["kin"])
    aero.update(extra_aero)
    proj.update(hub_proj)
    return tables, coef_exprs, aero, proj, outputs


# ---------------------------------------------------------------------------------------
# code generation
# ---------------------------------------------------------------------------------------
HEADER = '''"""GENERATED by ``python -m rotorlab.equations.derivation`` -- do not edit.

Tables of the weak form of the coupled flap-lag-torsion equations (see
:mod:`rotorlab.equations.derivation` and ``docs/theory/equations.md``).  A table entry is
``(time exponents over TIME, jet names, coefficient index)``; ``spatial_coefficients(p)``
evaluates every coefficient from the sectional parameters ``p`` (a mapping of arrays over
the span nodes); ``aero_kinematics`` and ``aero_projection`` are the aerodynamic kinematics
and the virtual-work projections of the loads (numpy arithmetic only, complex-step safe).
"""

# ruff: noqa: E501
from __future__ import annotations

import numpy as np

'''


def _code(expr: sp.Expr) -> str:
    return sp.pycode(expr, fully_qualified_modules=False)


def _expr_code(expr: sp.Expr, names: dict) -> str:
    s = sp.pycode(expr.xreplace(names))
    return s


def generate(hub=None, header: str = HEADER) -> str:
    """The source of :mod:`rotorlab.equations._generated` (with ``hub``, of
    :mod:`rotorlab.equations._generated_hub`: the blade on a moving hub)."""
    built = build_tables(hub)
    tables, coefs, aero, proj = built[:4]
    jets = list(JET_SYMBOLS) + ([] if hub is None else list(hub["jets"]) + list(hub["inflow"]))
    jet_names = {str(s) for s in jets}
    lines = _table_code(hub, header, tables)
    lines += _coefficient_code(coefs)
    keys = tuple(aero)
    kinematics = _kinematics_code(aero, keys, jet_names)
    lines += kinematics
    loads = [proj] + ([] if hub is None else [built[4]])
    used = sorted(
        {str(s) for e in aero.values() for s in e.free_symbols}
        | {str(s) for pr in loads for d in pr.values() for e in d.values() for s in e.free_symbols}
        | {"p_0_0", "p_0_1"}
    )
    used = [u for u in (str(s) for s in jets) if u in used]
    lines.append(f"AERO_JETS = {tuple(used)!r}")
    lines.append("")
    lines.append("")
    lines += _projection_code(
        "aero_projection", "Virtual-work coefficients: {test jet: {load: coefficient}}", proj
    )
    # derivatives of the kinematics and of the projections w.r.t. the jets
    jets_used = [sp.Symbol(u) for u in used]
    jacobian = _kinematics_jacobian_code(aero, keys, jets_used, jet_names)
    lines += jacobian
    if hub is None:  # the blade's kinematics with their set-up constants computed once
        lines += set_up_kinematics_code(kinematics[:-2], jacobian[:-2], jet_names)
    lines += _projection_jacobian_code(
        "aero_projection", "{test jet: {load: {jet: d coefficient / d jet}}}", proj, jets_used
    )
    if hub is not None:
        lines.append("")
        lines.append("")
        lines += _projection_code(
            "aero_outputs", "Rotor outputs of the loads: {output: {load: coefficient}}", built[4]
        )
        lines += _projection_jacobian_code(
            "aero_outputs", "{output: {load: {jet: d coefficient / d jet}}}", built[4], jets_used
        )
    lines.append("")
    return "\n".join(lines)


def _table_code(hub: dict | None, header: str, tables: dict) -> list[str]:
    """The header, the names (time functions, parameters, jets, test jets) and the weak-form
    tables of the generated module."""
    params = PARAMS + ["RC", "spin"] + ([] if hub is None else ["lfs"])
    lines = [header]
    lines.append(f"TIME = {tuple(TIME)!r}")
    lines.append(f"PARAMS = {tuple(params)!r}")
    lines.append(f"JETS = {tuple(str(s) for s in JET_SYMBOLS)!r}")
    test_jets = [f + str(k) for f, k in TEST_JETS]
    if hub is not None:
        lines.append(f"HUB_JETS = {tuple(str(s) for s in hub['jets'])!r}")
        lines.append(f"INFLOW_JETS = {tuple(str(s) for s in hub['inflow'])!r}")
        test_jets += [f"{f}0" for f in hub["tests"]]
    lines.append(f"TEST_JETS = {tuple(test_jets)!r}")
    lines.append("")
    for name, value in tables.items():
        lines.append(f"{name.upper()} = {_fmt(value)}")
        lines.append("")
    return lines


def _coefficient_code(coefs: list) -> list[str]:
    """``N_COEFFICIENTS`` and ``spatial_coefficients(p)``: every coefficient on the nodes."""
    lines = [f"N_COEFFICIENTS = {len(coefs)}", "", ""]
    lines.append("def spatial_coefficients(p):")
    lines.append('    """Every coefficient on the span nodes, (N_COEFFICIENTS, n_nodes)."""')
    used = sorted({str(s) for c in coefs for s in c.free_symbols})
    for name in used:
        lines.append(f"    {name} = p[{name!r}]")
    lines.append("    one = np.ones_like(x0)")
    lines.append("    return np.array([")
    for c in coefs:
        lines.append(f"        {_code(c)} * one,")
    lines.append("    ])")
    lines.append("")
    lines.append("")
    return lines


def _flow_inputs(aero: dict, jet_names: set) -> list[str]:
    """The assignments of the jets (from ``J``) and parameters (from ``p``) the section
    kinematics use."""
    syms = sorted(
        {str(s) for e in aero.values() for s in e.free_symbols} - {"mu", "spsi", "cpsi", "lam"}
    )
    return [f"    {name} = {'J' if name in jet_names else 'p'}[{name!r}]" for name in syms]


def _kinematics_code(aero: dict, keys: tuple, jet_names: set) -> list[str]:
    """``aero_kinematics(J, p, mu, spsi, cpsi, lam)``: the section velocities from the jets
    (common subexpressions eliminated)."""
    lines = ["def aero_kinematics(J, p, mu, spsi, cpsi, lam):"]
    lines.append(f'    """{", ".join(keys)} from the jets ``J`` (mapping jet name -> array)."""')
    lines += _flow_inputs(aero, jet_names)
    subs, reduced = sp.cse([aero[k] for k in keys], optimizations="basic")
    for sym, expr in subs:
        lines.append(f"    {sym} = {_code(expr)}")
    for key, expr in zip(keys, reduced, strict=True):
        lines.append(f"    {key} = {_code(expr)}")
    lines.append(f"    return {', '.join(keys)}")
    lines.append("")
    lines.append("")
    return lines


def _kinematics_jacobian_code(aero: dict, keys: tuple, jets_used: list, jet_names: set) -> list:
    """``aero_kinematics_jacobian(J, p, mu, spsi, cpsi, lam)``: each velocity's derivatives
    by the jets it depends on."""
    lines = ["def aero_kinematics_jacobian(J, p, mu, spsi, cpsi, lam):"]
    lines.append(
        '    """{flow velocity: {jet: d velocity / d jet}} (each a polynomial in the jets)."""'
    )
    lines += _flow_inputs(aero, jet_names)
    lines.append("    return {")
    for key in keys:
        parts = []
        for js in jets_used:
            dexpr = sp.expand(sp.diff(aero[key], js))
            if dexpr != 0:
                parts.append(f"{str(js)!r}: {_code(dexpr)}")
        lines.append(f"        {key!r}: {{{', '.join(parts)}}},")
    lines.append("    }")
    lines.append("")
    lines.append("")
    return lines


def _projection_code(name: str, doc: str, proj: dict) -> list[str]:
    """A function of the jets returning {row: {load: coefficient}}."""
    lines = [f"def {name}(J):", f'    """{doc} from the jets."""']
    syms = sorted({str(s) for d in proj.values() for e in d.values() for s in e.free_symbols})
    for sname in syms:
        lines.append(f"    {sname} = J[{sname!r}]")
    lines.append("    return {")
    for tj, d in proj.items():
        inner = ", ".join(f"{k!r}: {_code(v)}" for k, v in d.items())
        lines.append(f"        {tj!r}: {{{inner}}},")
    lines.append("    }")
    lines.append("")
    lines.append("")
    return lines


def _projection_jacobian_code(name: str, doc: str, proj: dict, jets_used: list) -> list[str]:
    """The jet derivatives of :func:`_projection_code`'s coefficients."""
    lines = [f"def {name}_jacobian(J):", f'    """{doc}."""']
    syms = sorted({str(s) for d in proj.values() for e in d.values() for s in e.free_symbols})
    for sname in syms:
        lines.append(f"    {sname} = J[{sname!r}]")
    lines.append("    return {")
    for tj, d in proj.items():
        loads = []
        for load, e in d.items():
            parts = []
            for js in jets_used:
                dexpr = sp.expand(sp.diff(e, js))
                if dexpr != 0:
                    parts.append(f"{str(js)!r}: {_code(dexpr)}")
            loads.append(f"{load!r}: {{{', '.join(parts)}}}")
        lines.append(f"        {tj!r}: {{{', '.join(loads)}}},")
    lines.append("    }")
    return lines


def _fmt(value) -> str:
    if isinstance(value, dict):
        inner = ",\n    ".join(f"{k!r}: {_fmt(v)}" for k, v in value.items())
        return "{\n    " + inner + ",\n}"
    return repr(value)


GENERATED = Path(__file__).with_name("_generated.py")


def main() -> None:  # pragma: no cover - run by hand
    GENERATED.write_text(generate())
    print(f"wrote {GENERATED}")


if __name__ == "__main__":  # pragma: no cover
    main()

__all__ = ["generate", "build_tables", "weak_form", "lagrangian"]
