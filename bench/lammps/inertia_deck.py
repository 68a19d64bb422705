#!/usr/bin/env python3
"""Turns a J* = 1 deck written by `rubble export-lammps` into one with J* = X: stock LAMMPS gives
a disc J = m R²/2 (fix nve/sphere disc) and no fix scales it, so a python/invoke fix multiplies
every torque by 1/J* after the forces are computed (post_force), which is the same dynamics as
J = J* m R²/2 (ω̇ = τ/J); the rotational-energy column is multiplied by J* to match rubble's.
Optionally adds LAMMPS's tangential dashpot x_γ,t (ratio to the normal one) — a departure from
the paper's law, for the candidate test of docs/FLYWHEELS.md.

Run: bench/lammps/inertia_deck.py DECK_DIR JSTAR [XGAMMAT]   (rewrites DECK_DIR/in.rubble)
Needs Debian's python3-lammps (the `lammps` module the embedded interpreter imports)."""
import re
import sys

deck, jstar = sys.argv[1], float(sys.argv[2])
xgt = float(sys.argv[3]) if len(sys.argv) > 3 else 0.0
path = deck + "/in.rubble"
text = open(path).read()
move = "fix             move all nve/sphere disc\n"
if move not in text:
    sys.exit("inertia_deck: the deck has no 'nve/sphere disc' line (write it with J* = 1)")
hook = f'''# J* = {jstar:g}: LAMMPS integrates J = m R^2/2; the torque is scaled by 1/J* after the forces
# (post_force), so omega' = torque / (J* m R^2/2) as in rubble (bench/lammps/inertia_deck.py).
python          scale_torque here """
_lmp = None
def scale_torque(ptr, *_):
    global _lmp
    if _lmp is None:
        from lammps import lammps
        _lmp = lammps(ptr=ptr)
    n = _lmp.extract_global("nlocal")
    t = _lmp.numpy.extract_atom("torque", nelem=n, dim=3)
    t[:, 2] *= {1.0 / jstar!r}
"""
fix             spin all python/invoke 1 post_force scale_torque
'''
text = text.replace("# J* = 1: a disc's own inertia, J = m R^2 / 2.\n", "")
text = text.replace(move, hook + move)
text = text.replace("variable        ker atom 0.25*mass*v_w*c_grain[2]*c_grain[2]",
                    f"variable        ker atom {0.25 * jstar!r}*mass*v_w*c_grain[2]*c_grain[2]")
if xgt > 0:
    text, n = re.subn(r"(tangential linear_history \S+ )0\.0( \S+)", rf"\g<1>{xgt!r}\g<2>", text)
    if n != 1:
        sys.exit("inertia_deck: no 'tangential linear_history k_t 0.0 mu' to give a dashpot")
    text = text.replace("no tangential dashpot.", f"tangential dashpot x_gamma,t = {xgt:g} (departure).")
open(path, "w").write(text)
