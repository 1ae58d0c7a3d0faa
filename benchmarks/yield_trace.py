"""Print the trace of the paste yield's base coefficient Y to Carbopol's 42 Pa through the
two-sphere test (``pcdem_cli/synth/yield_trace.py``): the plastic force of the Bingham bridge
beside Y·V_u along the test's separations, and Y.

    python benchmarks/yield_trace.py
"""

from pcdem_cli.synth.yield_trace import traced_yield_base


def main() -> None:
    y, s, force, v_u = traced_yield_base()
    print("| separation (mm) | F_p (mN) | V_u (µL) | Y·V_u (mN) |")
    print("|---|---|---|---|")
    for k in range(0, s.size, s.size // 8):
        print(f"| {s[k] * 1e3:.2f} | {force[k] * 1e3:.3f} | {v_u[k] * 1e9:.2f} "
              f"| {y * v_u[k] * 1e3:.3f} |")
    print(f"\nY = {y:.3g} N/m³ (Carbopol, K = 1); times K for the specimen's paste")


if __name__ == "__main__":
    main()
