"""The blade on a moving hub: the derivation, its tables and their evaluation.

Independent sources:

* an exact evaluation of the kinematics (``hub_exact.py``: matrix exponential for the
  shaft's rotation, the exact Euler sequence and inextensibility) with the generalised
  inertial forces by d'Alembert's principle, against the tables' structural-inertial rows
  (hub loads and the hub-motion terms of the blade's equations) -- they differ at third
  order in the deflections and hub motion, the order the derivation truncates at;
* the exact relative wind of tilted, moving sections against the generated aerodynamic
  kinematics (third order likewise), and the exact virtual displacement of a section under
  hub motion against the generated projections of the loads;
* with the hub at rest, the blade's own assembly (a separate derivation path);
* central differences of a full evaluation of the aerodynamic rows against the chain-rule
  Jacobians of :class:`rotorlab.equations.hub.HubAssembly`.
"""

from __future__ import annotations

import math

import attrs
import numpy as np
import pytest

from rotorlab.aero.base import SectionFlow
from rotorlab.cases import get_case
from rotorlab.equations import _generated_hub as gh
from rotorlab.equations.hub import HubAssembly
from rotorlab.models import OperatingPoint, get_model
from tests.equations.hub_exact import ExactBlade, rz

CASE = get_case("soft-inplane")
THETA = 0.12
HUB = ("hX", "hY", "hZ", "aX", "aY", "aZ")


def _model(*, e1=0.03, beta_p=0.04, mu=0.25):
    blade = attrs.evolve(CASE.blade, X_I=0.004, hub_offset=e1, precone=beta_p)
    op = OperatingPoint.prescribed(mu=mu, theta_0=THETA, lambda_0=0.04, lambda_c=0.0, alpha_R=-0.05)
    return get_model("cflt", blade=blade, aerodynamics=CASE.aerodynamics, lock_number=5.5, trim=op)


@pytest.fixture(scope="module")
def setup():
    model = _model()
    hub = HubAssembly(model.assembly, lift_slope=2 * math.pi, free_stream_inflow=-0.0125)
    return model, hub, hub.tensors()


@pytest.mark.slow
def test_hub_tables_are_current():
    """Regenerating reproduces the committed tables (``python -m
    rotorlab.equations.hub_derivation`` after changing either derivation)."""
    from rotorlab.equations import hub_derivation

    assert hub_derivation.generate() == hub_derivation.GENERATED.read_text()


def test_blade_rows_with_the_hub_at_rest_are_the_blades_own(setup):
    """Hub at rest: the hub tables' blade rows are the blade's equations, structural and
    aerodynamic, forces and Jacobians (round-off)."""
    model, hub, full = setup
    a, n, ne = model.assembly, model.n_dof, hub.ne
    rng = np.random.default_rng(4)
    psi = np.array([0.3, 2.0, 4.4])
    z = 0.03 * rng.standard_normal((psi.size, 3 * n))
    G, J = hub.evaluate(full, psi, hub.extend(z))
    Gb, Jb = a.structural(psi, z)
    cols = [t * ne + i for t in range(3) for i in range(n)]
    np.testing.assert_allclose(G[:, :n], Gb, atol=1e-14 * np.max(np.abs(Gb)) + 1e-16)
    np.testing.assert_allclose(J[:, :n][:, :, cols], Jb, atol=1e-13 * np.max(np.abs(Jb)))
    Ga, Ja, _Go, _Jo = hub.aerodynamic(psi, z)
    Gab, Jab = a.aero_jacobian(psi, z)
    np.testing.assert_allclose(Ga[:, :n], Gab, atol=1e-14)
    np.testing.assert_allclose(Ja[:, :n][:, :, cols], Jab, atol=1e-13)


def _split(z_ext, n):
    ne = n + 6
    return [z_ext[t * ne : (t + 1) * ne] for t in range(3)]


def test_inertial_rows_match_exact_kinematics(setup):
    """Hub loads and hub-motion terms: the tables against d'Alembert with exact kinematics;
    the difference falls as the cube of the amplitude (second-order equations)."""
    model, hub, full = setup
    n, ne = model.n_dof, hub.ne
    exact = ExactBlade(model, THETA)
    rng = np.random.default_rng(11)
    base = rng.standard_normal(3 * ne)
    psi0 = 0.8
    errs = []
    for eps in (0.02, 0.01):
        ze = eps * base
        Q0, Q1, Q2 = _split(ze, n)
        E = exact.inertial_forces(Q0, Q1, Q2, psi0)
        Eh = exact.inertial_forces(
            np.r_[Q0[:n], np.zeros(6)], np.r_[Q1[:n], np.zeros(6)], np.r_[Q2[:n], np.zeros(6)], psi0
        )
        G, _J = hub.evaluate(full, np.array([psi0]), ze[None, :])
        G0, _J0 = hub.evaluate(
            full, np.array([psi0]), hub.extend(np.r_[Q0[:n], Q1[:n], Q2[:n]])[None, :]
        )
        # hub rows: kinetic energy only; blade rows: the change with the hub's motion
        got = np.r_[G[0, :n] - G0[0, :n], G[0, n:]]
        ref = np.r_[E[:n] - Eh[:n], E[n:]]
        errs.append(np.max(np.abs(got - ref)))
        scale = np.max(np.abs(ref))
    order = math.log(errs[0] / errs[1], 2)
    assert order == pytest.approx(3.0, abs=0.3)
    assert errs[1] < 2e-5 * scale / 0.01  # relative to the first-order size
    # the centrifugal pull of the undeflected blade on the hub: m Omega^2 times the radial
    # distance of its mass centre, e1 + x0 cos(beta_p) - X_I sin(theta) sin(beta_p)
    G00, _ = hub.evaluate(full, np.array([psi0]), np.zeros((1, 3 * ne)))
    s = model.assembly.blade
    t, w = np.polynomial.legendre.leggauss(40)
    x = 0.5 * (t + 1)
    sec = s.sections(x)
    sb, cb = math.sin(s.precone), math.cos(s.precone)
    arm = s.hub_offset + s.length * x * cb - sec.X_I * math.sin(THETA) * sb
    pull = np.sum(0.5 * w * s.length * sec.mass * arm)
    assert G00[0, n] == pytest.approx(pull, rel=1e-12)


def _ext_jets(model, hub, psi, ze, ell):
    """Jet values on the aerodynamic nodes for extended jets and inflow jets."""
    a, n, ne = model.assembly, model.n_dof, hub.ne
    S = a.aero_setup(psi)
    q_jets = np.concatenate([ze[t * ne : t * ne + n] for t in range(3)])
    J = {k: v[0] for k, v in a.jets_at(S, q_jets[None, :]).items()}
    shape = S["x"][0].shape
    for name in gh.HUB_JETS:
        f, _k, tt = name.split("_")
        J[name] = np.full(shape, ze[int(tt) * ne + n + HUB.index(f)])
    for i, name in enumerate(gh.INFLOW_JETS):
        J[name] = np.full(shape, ell[i])
    return S, J


def _generated_jets(model, hub, x, ze):
    """The blade and hub jets of extended jets ``ze`` at span stations x (generated names)."""
    a, n, ne = model.assembly, model.n_dof, hub.ne
    sh = a._shapes(x)
    J = {}
    for name in gh.JETS:
        f, k, tt = name.split("_")
        o, c = a.offsets[f], a.counts[f]
        J[name] = sh[(f, int(k))] @ ze[int(tt) * ne + o : int(tt) * ne + o + c]
    for name in gh.HUB_JETS:
        f, _k, tt = name.split("_")
        J[name] = ze[int(tt) * ne + n + HUB.index(f)] + 0 * x
    return J


def test_aerodynamic_kinematics_with_hub_motion_are_exact_to_second_order(setup):
    """U_T, U_P, U_R and the body's pitch rate about the span against the exact relative
    wind of tilted moving sections (third-order difference)."""
    model, hub, _full = setup
    n, ne = model.n_dof, hub.ne
    exact = ExactBlade(model, THETA)
    rng = np.random.default_rng(5)
    base = rng.standard_normal(3 * ne)
    lbase = rng.standard_normal(3)
    psi0, mu, lfs, lam_i = 1.3, 0.25, -0.0125, 0.05
    errs = []
    for eps in (0.02, 0.01, 0.005):
        ze = eps * base
        ell = eps * lbase
        Q0, Q1, _Q2 = _split(ze, n)
        x = exact.x
        a = model.assembly
        # the generated kinematics at the exact blade's nodes
        J = _generated_jets(model, hub, x, ze)
        J["l0_0_0"], J["l1_0_0"], J["l2_0_0"] = (ell[i] + 0 * x for i in range(3))
        p = {
            "x0": a.length * x,
            "e1": a.e1 + 0 * x,
            "sb": math.sin(a.beta_p) + 0 * x,
            "cb": math.cos(a.beta_p) + 0 * x,
            "spin": 1.0 + 0 * x,
            "lfs": lfs + 0 * x,
        }
        got = gh.aero_kinematics(J, p, mu, math.sin(psi0), math.cos(psi0), lfs + lam_i + 0 * x)
        ref = exact.flow(
            Q0, Q1, psi0, mu, lfs, lam_i, lambda X, Y, ell=ell: ell[0] + ell[1] * X + ell[2] * Y
        )[:4]
        errs.append(max(np.max(np.abs(g - r)) for g, r in zip(got, ref, strict=True)))
    for a, b in zip(errs[:-1], errs[1:], strict=True):
        assert math.log(a / b, 2) == pytest.approx(3.0, abs=0.3)
    assert errs[-1] < 2e-5


def test_load_projections_on_hub_motion_are_exact_to_second_order(setup):
    """The virtual work of unit loads on the hub's virtual motion, and the rotor outputs
    (the shaft force and its first moments over the disk), against the exact section
    displacement and frames."""
    model, hub, _full = setup
    n, ne = model.n_dof, hub.ne
    exact = ExactBlade(model, THETA)
    rng = np.random.default_rng(8)
    base = rng.standard_normal(3 * ne)
    psi0 = 2.1
    errs = []
    for eps in (0.02, 0.01, 0.005):
        ze = eps * base
        Q0, _Q1, _Q2 = _split(ze, n)
        a = model.assembly
        x = exact.x
        J = _generated_jets(model, hub, x, ze)
        J.update(
            x0=a.length * x,
            e1=a.e1 + 0 * x,
            sb=math.sin(a.beta_p) + 0 * x,
            cb=math.cos(a.beta_p) + 0 * x,
        )
        proj = gh.aero_projection(J)
        outs = gh.aero_outputs(J)
        f0 = exact.inertial(Q0, psi0, axial=False)
        got, ref = [], []
        step = 1e-30
        for i, name in enumerate(HUB):
            Qc = Q0.astype(complex)
            Qc[n + i] += 1j * step
            fc = exact.inertial(Qc, psi0, axial=False)
            dr = fc["r"].imag / step
            dR = fc["rotation"].imag / step
            W = dR @ f0["rotation"].T
            dth = np.array([W[2, 1], W[0, 2], W[1, 0]])
            terms = proj[f"{name}0"]
            for load, e in (("p_y", f0["e_eta0"]), ("p_z", f0["e_zeta0"])):
                got.append(terms.get(load, 0.0) + 0 * x)
                ref.append(np.sum(e * dr, 0))
            got.append(terms.get("q_x", 0.0) + 0 * x)
            ref.append(np.sum(f0["e_x"] * dth[:, None], 0))
        # outputs in the tilted shaft frame about the hub centre
        Rb = f0["rotation"]
        centre = (rz(psi0) @ Q0[n : n + 3])[:, None]
        arm = f0["r"] - centre
        rX = np.sum(Rb[:, 0][:, None] * arm, 0)
        rY = np.sum(Rb[:, 1][:, None] * arm, 0)
        for load, e in (("p_y", f0["e_eta0"]), ("p_z", f0["e_zeta0"])):
            normal = np.sum(Rb[:, 2][:, None] * e, 0)
            for o, r_ in (("FZ", 1.0), ("MX", rY), ("MY", -rX)):
                got.append(outs[o].get(load, 0.0) + 0 * x)
                ref.append(r_ * normal)
        errs.append(max(np.max(np.abs(g - r)) for g, r in zip(got, ref, strict=True)))
    for a_, b_ in zip(errs[:-1], errs[1:], strict=True):
        assert math.log(a_ / b_, 2) == pytest.approx(3.0, abs=0.3)
    assert errs[-1] < 2e-5


def _aero_rows(model, hub, psi, ze, ell):
    """The aerodynamic rows (blade and hub) and outputs by direct evaluation of the
    generated kinematics and projections and the aerodynamics' loads (no chain rule)."""
    a, n, ne = model.assembly, model.n_dof, hub.ne
    S, J = _ext_jets(model, hub, np.array([psi]), ze, ell)
    p = {k: v[0] for k, v in S["params"].items()}
    p["lfs"] = hub.lfs + 0 * p["x0"]
    J.update(p)
    U_T, U_P, U_R, THD = gh.aero_kinematics(J, p, a.mu, S["spsi"][0], S["cpsi"][0], S["lam"][0])
    flow = SectionFlow(
        x=S["radial"][0],
        U_T=U_T,
        U_P=U_P,
        U_R=U_R,
        theta=S["theta"][0] + J["p_0_0"],
        theta_dot=S["theta_dot"][0] + J["p_0_1"] + THD,
        semichord=S["semichord"][0],
        ac_offset=S["ac_offset"][0],
        reversed=S["reversed"][0],
    )
    loads = a.aero.loads(flow)
    proj = gh.aero_projection(J)
    scale = a.load_factor * S["ratio"][0] * S["W"][0]
    rows = np.zeros(ne)
    for te, coefs in proj.items():
        d = sum(c * getattr(loads, load) for load, c in coefs.items())
        if te in S["weighted_tests"]:
            rows[:n] += np.sum(d[:, None] * S["weighted_tests"][te][0], axis=0)
        else:
            rows[n + HUB.index(te[:-1])] += np.sum(d * scale)
    outs = gh.aero_outputs(J)
    k = hub.lift_slope * a.geometry.reference_semichord / math.pi
    out = np.array(
        [
            np.sum(
                sum(c * getattr(loads, load) for load, c in outs[o].items())
                * k
                * S["ratio"][0]
                * S["W"][0]
            )
            for o in ("FZ", "MX", "MY")
        ]
    )
    return rows, out


def test_coupling_jacobians_match_central_differences(setup):
    """The hub-coupling Jacobians (hub-motion and inflow columns of every row, and the
    blade columns of the hub rows and outputs) against central differences of a direct
    evaluation of the aerodynamic rows plus the full structural tables."""
    model, hub, full = setup
    n, ne = model.n_dof, hub.ne
    rng = np.random.default_rng(2)
    psi = 1.7
    z = 0.02 * rng.standard_normal(3 * n)
    cp = hub.coupling(np.array([psi]), z[None, :])
    ze0 = hub.extend(z[None, :])[0]
    hcols = [t * ne + n + j for t in range(3) for j in range(6)]
    bcols = [t * ne + i for t in range(3) for i in range(n)]

    def total(ze, ell):
        G, _ = hub.evaluate(full, np.array([psi]), ze[None, :])
        rows, out = _aero_rows(model, hub, psi, ze, ell)
        return G[0] + rows, out

    h = 1e-6
    ni = len(gh.INFLOW_JETS)
    icols = [3 * ne + i for i in range(ni)]
    fd_rows = np.zeros((ne, 3 * ne + ni))
    fd_out = np.zeros((3, 3 * ne + ni))
    for c in hcols + bcols + icols:
        ze_p, ze_m = ze0.copy(), ze0.copy()
        ell_p, ell_m = np.zeros(ni), np.zeros(ni)
        if c < 3 * ne:
            ze_p[c] += h
            ze_m[c] -= h
        else:
            ell_p[c - 3 * ne] += h
            ell_m[c - 3 * ne] -= h
        gp, op = total(ze_p, ell_p)
        gm, om = total(ze_m, ell_m)
        fd_rows[:, c] = (gp - gm) / (2 * h)
        fd_out[:, c] = (op - om) / (2 * h)
    scale = np.max(np.abs(fd_rows))
    tol = dict(rtol=1e-6, atol=1e-8 * scale)
    np.testing.assert_allclose(cp.blade_hub[0], fd_rows[:n, hcols], **tol)
    np.testing.assert_allclose(cp.blade_inflow[0], fd_rows[:n, icols], **tol)
    np.testing.assert_allclose(cp.hub_blade[0], fd_rows[n:, bcols], **tol)
    np.testing.assert_allclose(cp.hub_hub[0], fd_rows[n:, hcols], **tol)
    np.testing.assert_allclose(cp.hub_inflow[0], fd_rows[n:, icols], **tol)
    oscale = np.max(np.abs(fd_out))
    otol = dict(rtol=1e-6, atol=1e-8 * oscale)
    np.testing.assert_allclose(cp.outputs_blade[0], fd_out[:, bcols], **otol)
    np.testing.assert_allclose(cp.outputs_hub[0], fd_out[:, hcols], **otol)
    np.testing.assert_allclose(cp.outputs_inflow[0], fd_out[:, icols], **otol)
    # the hub loads themselves: the full evaluation at the hub at rest
    g0, o0 = total(ze0, np.zeros(ni))
    np.testing.assert_allclose(cp.hub[0], g0[n:], rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(cp.outputs[0], o0, rtol=1e-12, atol=1e-16)


@pytest.mark.slow
def test_rotor_term_listing_is_current():
    """docs/theory/rotor_terms.md is what docs/theory/make_rotor_terms.py prints."""
    from tests.equations.test_derivation import assert_listing_current

    assert_listing_current("make_rotor_terms.py", "rotor_terms.md")
