"""The paper's soft in-plane rotor on a BO-105-like body: ground and air resonance.

Run ``python docs/validation/make_soft_inplane_on_body.py`` (about 10 minutes on the
2-core machine); it writes the figures of ``docs/validation/rotor.md`` (its last section) to
``docs/figures/rotor/`` and prints the page's tables.  ``--fast`` runs a coarse grid.

The rotor is the paper's soft in-plane case exactly (``rotorlab.cases``: 2-2-2 modes,
gamma = 5.5, sigma = 0.07, N = 4, lag 0.732/rev, propulsive trim at C_W = 0.005, F = -1,
uniform inflow, k = 2, no structural damping unless stated).  The body and the gear are
that section's: every number and where it comes from.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from rotorlab.analysis import Analysis, RotorAnalysis
from rotorlab.cases import get_case

OUT = Path(__file__).resolve().parents[1] / "figures" / "rotor"

# -- the BO-105 data (docs/validation/rotor.md, 'The question the paper left open') ------------
R = 4.91  # m
OMEGA = 44.4  # rad/s
CHORD = 0.27  # m
RHO = 1.225  # kg/m^3
GAMMA = 5.5  # the paper's
M0 = RHO * 2.0 * math.pi * CHORD * R * 3.0 / GAMMA  # kg/m: gamma = rho a c R^4 / (m0 R^3 / 3)
BLADE_MASS = M0 * R  # the paper's uniform blade
I_XX, I_YY = 1433.0, 4973.0  # kg m^2, the aircraft (AR-280 table 6.2.1 / Padfield)
GROSS_MASS = 2200.0  # kg
H_HUB = 1.48  # m, hub above the centre of mass (Padfield)
H_GROUND = 2.9  # m, hub above the ground: assumed (BO-105 height 3.0 m)
M0R3 = M0 * R**3


def free_body(inertia_scale: float = 1.0, height: float = H_HUB) -> dict:
    """The fuselage in free flight: the aircraft's inertias without the blades' masses at
    the hub (the rotor model adds them, and its own dynamics)."""
    rotor_mass = 4 * BLADE_MASS
    return {
        "inertia_x": inertia_scale * (I_XX - rotor_mass * height**2) / M0R3,
        "inertia_y": inertia_scale * (I_YY - rotor_mass * height**2) / M0R3,
        "height": height / R,
    }


def ground_body(roll_hz: float, pitch_hz: float = 2.5, damping: float = 0.03) -> dict:
    """The fuselage on its skids (assumed gear, section 1): pitch and roll about a point on
    the ground, body-alone frequencies roll_hz, pitch_hz (at the nominal rotor speed's
    nondimensional time) and damping fractions."""
    rotor_mass = 4 * BLADE_MASS
    body_mass = GROSS_MASS - rotor_mass
    h_cg = H_GROUND - H_HUB  # centre of mass above the ground
    ix = (I_XX - rotor_mass * H_HUB**2) + body_mass * h_cg**2
    iy = (I_YY - rotor_mass * H_HUB**2) + body_mass * h_cg**2
    return {
        "inertia_x": ix / M0R3,
        "inertia_y": iy / M0R3,
        "height": H_GROUND / R,
        "frequency_x": 2 * math.pi * roll_hz / OMEGA,
        "frequency_y": 2 * math.pi * pitch_hz / OMEGA,
        "damping_x": damping,
        "damping_y": damping,
    }


def air_resonance(mus, damping_lag) -> dict[str, list[float]]:
    """Regressing lag real part (k = 2) against mu: fixed hub (the isolated blade's lag 1),
    on the free body, on the free body with Pitt-Peters inflow states."""
    case = get_case("soft-inplane")
    over = {} if damping_lag is None else {"damping_lag": damping_lag}
    out: dict[str, list[float]] = {"fixed hub": [], "body": [], "body + Pitt-Peters": []}
    blade = Analysis(case, k=(2,), **over)
    body = RotorAnalysis(case, body="pitch-roll", body_options=free_body(), k=(2,), **over)
    pp = RotorAnalysis(
        case,
        body="pitch-roll",
        body_options=free_body(),
        inflow_dynamics="pitt-peters",
        k=(2,),
        **over,
    )
    for mu in mus:
        out["fixed hub"].append(blade.run(mu=mu).stability[2].least_damped("lag 1").real)
        out["body"].append(body.run(mu=mu).stability[2].least_damped("regressing lag 1").real)
        out["body + Pitt-Peters"].append(
            pp.run(mu=mu).stability[2].least_damped("regressing lag 1").real
        )
    return out


def ground_resonance(speeds, roll_hz, damping_lag=None):
    """(frequencies, real parts) of the regressing lag, body roll and body pitch against
    rotor speed, on the assumed gear, in hover at a low collective (moment trim, theta_0 =
    3 deg, alpha_R = 0: a run-up on the ground)."""
    case = get_case("soft-inplane")
    over = {} if damping_lag is None else {"damping_lag": damping_lag}
    ra = RotorAnalysis(
        case,
        body="pitch-roll",
        body_options=ground_body(roll_hz),
        procedure="moment",
        k=(2,),
        solver_options={"steps": 252, "response_steps": 504},  # stiff torsion at low speed
        theta_0=math.radians(3.0),
        alpha_R=0.0,
        **over,
    )
    modes = ("regressing lag 1", "body roll", "body pitch")
    freq = {m: [] for m in modes}
    real = {m: [] for m in modes}
    for s in speeds:
        st = ra.run(mu=0.0, rotor_speed=s).stability[2]
        for m in modes:
            e = st.least_damped(m)
            freq[m].append(e.imag * s)  # per rev of the nominal speed
            real[m].append(e.real * s)  # per unit nominal time
    return freq, real


def _table(title, columns, rows) -> str:
    head = "| " + title + " | " + " | ".join(columns) + " |"
    sep = "|---" * (len(columns) + 1) + "|"
    body = [
        "| " + name + " | " + " | ".join(f"{v:+.4f}" for v in vals) + " |" for name, vals in rows
    ]
    return "\n".join([head, sep, *body])


def main() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ap = argparse.ArgumentParser()
    ap.add_argument("--fast", action="store_true")
    ap.add_argument("--part", choices=("all", "air", "ground"), default="all")
    args = ap.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    print(f"m0 = {M0:.3f} kg/m, blade {BLADE_MASS:.1f} kg, m0 R^3 = {M0R3:.0f} kg m^2")
    print("free body", {k: round(v, 4) for k, v in free_body().items()})
    print("ground body (1.5 Hz)", {k: round(v, 4) for k, v in ground_body(1.5).items()})

    if args.part in ("all", "air"):
        # -- air resonance against mu ------------------------------------------------------------
        mus = [0.0, 0.2, 0.4] if args.fast else [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4]
        fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
        for ax, (label, dl) in zip(
            axes,
            (("no structural damping", None), ("paper's damping (0.005, 0.0008)", (0.005, 0.0008))),
            strict=True,
        ):
            res = air_resonance(mus, dl)
            print(f"\n### Regressing lag mode, k = 2, {label}\n")
            print(_table("real part per rev", [f"mu = {m:g}" for m in mus], list(res.items())))
            for name, vals in res.items():
                ax.plot(mus, vals, marker="o", label=name)
            ax.axhline(0.0, color="k", lw=0.8)
            ax.set_title(label)
            ax.set_xlabel("advance ratio mu")
        axes[0].set_ylabel("real part of the regressing lag exponent (per rev)")
        axes[0].legend()
        fig.tight_layout()
        fig.savefig(OUT / "air_resonance_mu.png", dpi=120)

        # -- sensitivity of the hover and mu = 0.2 points --------------------------------------
        case = get_case("soft-inplane")
        variants = {
            "BO-105 body (section 1)": free_body(),
            "inertias x 0.6": free_body(0.6),
            "inertias x 1.4": free_body(1.4),
            "hub 1.38 m above the cg (TR-75-50)": free_body(height=1.379),
        }
        rows = []
        for name, opts in variants.items():
            vals = []
            for infl in (None, "pitt-peters"):
                ra = RotorAnalysis(
                    case, body="pitch-roll", body_options=opts, inflow_dynamics=infl, k=(2,)
                )
                for mu in (0.0, 0.2):
                    vals.append(ra.run(mu=mu).stability[2].least_damped("regressing lag 1").real)
            rows.append((name, vals))
        print("\n### Sensitivity (regressing lag, k = 2, no structural damping)\n")
        print(_table("body", ["hover", "mu = 0.2", "hover, PP", "mu = 0.2, PP"], rows))

        # -- the BO-105's measured lag frequency and damping against the flight test -----------
        ra = RotorAnalysis(
            case,
            body="pitch-roll",
            body_options=free_body(),
            inflow_dynamics="pitt-peters",
            k=(2,),
            damping_lag=(0.017, 0.0),
        )
        e = ra.run(mu=0.19, lag_frequency=0.66).stability[2].least_damped("regressing lag 1")
        print(
            f"\nlag 0.66/rev, 1.7 % lag damping, mu = 0.19 (80 kt), Pitt-Peters: regressing lag "
            f"{e.real:+.5f} {e.imag:+.4f}i, damping ratio {e.damping_ratio:.4f}, "
            f"{e.imag * OMEGA:.2f} rad/s"
        )

    # -- ground resonance against rotor speed ---------------------------------------------
    if args.part in ("all", "ground"):
        ground_part(plt, args.fast)


def ground_part(plt, fast: bool) -> None:
    """The run-up on the assumed gear: frequencies and the least damped real part of the
    lag-body modes against rotor speed, without and with lag damping."""
    speeds = np.linspace(0.5, 1.15, 6) if fast else np.round(np.arange(0.5, 1.1501, 0.025), 3)
    modes = ("regressing lag 1", "body roll", "body pitch")
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 7.5), sharex=True)
    rows = []
    for roll_hz, colour in ((1.0, "C0"), (1.5, "C1"), (2.0, "C2")):
        worst = {}
        for dl, style in ((None, "-"), ((0.01, 0.0), "--")):
            freq, real = ground_resonance(speeds, roll_hz, dl)
            top = np.max(np.array([real[m] for m in modes]), axis=0)
            tag = f"gear roll {roll_hz:g} Hz" + (", 1 % lag damping" if dl else "")
            a2.plot(speeds, top, style, color=colour, label=tag)
            low = speeds < 1.05  # the gear roll crossings (the pitch one is near 110 %)
            below = (max(top[low]), speeds[low][int(np.argmax(top[low]))])
            worst[dl is not None] = (max(top), speeds[int(np.argmax(top))], below)
            if dl is None:
                for m, mk in zip(modes, ("o", "s", "^"), strict=True):
                    a1.plot(speeds, freq[m], mk + "-", color=colour, ms=3, lw=0.8)
        # the lag damping that makes the worst point neutral, linear in the damping
        # between the two runs (the real part is linear in a small modal damping)
        r0, r1 = worst[False][0], worst[True][0]
        needed = 0.01 * r0 / (r0 - r1) if r0 > 0 and r0 > r1 else 0.0
        # checked: 1.1 times that damping on a 0.01 grid about the worst speed
        at = worst[False][1]
        fine = [round(at + d, 3) for d in (-0.02, -0.01, 0.0, 0.01, 0.02)]
        _f, real = ground_resonance(fine, roll_hz, (1.1 * needed, 0.0))
        check = float(np.max(np.array([real[m] for m in modes])))
        rows.append((roll_hz, worst, needed, check))
    a1.set_ylabel("fixed-frame frequency (per nominal rev)")
    a1.set_title("regressing lag (o), body roll (s), body pitch (^) on the assumed gear")
    a2.axhline(0.0, color="k", lw=0.8)
    a2.set_ylabel("least damped lag-body real part (per nominal rev)")
    a2.set_xlabel("rotor speed / 44.4 rad/s")
    a2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(OUT / "ground_resonance.png", dpi=120)
    print("\n### Ground resonance: the least damped lag-body mode over the run-up\n")
    print(
        "| gear roll | no lag damping: below 105 % (speed) | over the run-up (speed) | "
        "1 % lag damping: below 105 % (speed) | over the run-up (speed) | lag damping for a "
        "neutral worst point (linear) | largest real part with 1.1 times it (0.01 grid) |"
    )
    print("|---|---|---|---|---|---|---|")
    for roll_hz, worst, needed, check in rows:
        w0, w1 = worst[False], worst[True]
        print(
            f"| {roll_hz:g} Hz | {w0[2][0]:+.5f} ({w0[2][1]:.3f}) | {w0[0]:+.5f} ({w0[1]:.3f}) "
            f"| {w1[2][0]:+.5f} ({w1[2][1]:.3f}) | {w1[0]:+.5f} ({w1[1]:.3f}) "
            f"| {100 * needed:.2f} % | {check:+.5f} |"
        )


if __name__ == "__main__":
    main()
