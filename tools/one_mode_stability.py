#!/usr/bin/python3
"""One bead on one pore cell, stepped as porebox steps it (symplectic Euler, the cell's
pressure from the step before): the largest stable step over every drainage number
lambda = dt B T / V, with the step's pressure increment added after the flow solve
(eq 15) or taken into it as the theta scheme's source (fluid.increment = in_solve).
docs/stability.md quotes its output. Units: m = 1, kn = 1, k_f the cell's spring."""
import numpy as np


def amplification(h, kn, kf, lam, theta, in_solve):
    # state (x_n, v_n, u_(n-1)) -> (x_(n+1), v_(n+1), u_n)
    memory = (1 - (1 - theta) * lam) / (1 + theta * lam)  # what the solve leaves of u_(n-1)
    response = 1 / (1 + theta * lam) if in_solve else 1.0  # what reaches the bead of du
    m = np.zeros((3, 3))
    for j in range(3):
        x, v, u_prev = np.eye(3)[j]
        u = memory * u_prev + response * kf * h * v  # du from the last displacement h v_n
        v1 = v + h * (-kn * x - u)
        m[:, j] = [x + h * v1, v1, u]
    return max(abs(np.linalg.eigvals(m)))


def largest_stable_step(kf, theta, in_solve, kn=1.0):
    lams = np.concatenate([[0.0], np.logspace(-3, 4, 200)])
    best = 0.0
    for h in np.linspace(0.01, 3.0, 600):
        if max(amplification(h, kn, kf, lam, theta, in_solve) for lam in lams) > 1 + 1e-9:
            break
        best = h
    return best


if __name__ == "__main__":
    for kf in (1.0, 3.0, 15.5):
        spring = 2 / np.sqrt(1 + kf)
        for theta in (0.6, 1.0):
            after = largest_stable_step(kf, theta, False)
            inside = largest_stable_step(kf, theta, True)
            print(f"k_f/kn {kf:5.1f} theta {theta}: undrained spring's limit {spring:.3f}; "
                  f"after the solve {after:.3f} ({after / spring:.2f}); in the solve {inside:.3f} ({inside / spring:.2f})")
