"""Code generation: the jet-independent part of a generated function, computed once.

The generated section kinematics (:func:`rotorlab.equations._generated.aero_kinematics` and
its Jacobian) are polynomials in the jets whose coefficients depend on the set-up only (the
blade's geometry, mu, the azimuth and the inflow at the span nodes).  The quasilinearization
evaluates them three times per set-up, with new jets each time: :func:`split_function`
rewrites such a function into the constant subexpressions (evaluated once per set-up) and
the rest, which reads them.  Only whole subtrees of the parsed expressions are moved, and
Python evaluates an expression tree bottom-up, so the values are bit-identical to the
function's own.
"""

from __future__ import annotations

import ast

__all__ = ["set_up_kinematics_code", "split_function"]


def split_function(
    source: str, jets: set[str], prefix: str, seen: dict[str, str] | None = None
) -> tuple[list[tuple[str, str]], list[str], list[str]]:
    """Split a generated function into its jet-independent and jet-dependent parts.

    Parameters
    ----------
    source : str
        The function's source: assignments ``name = J['...']`` (jets), ``name = p['...']``
        (parameters), other assignments, and a final ``return``.
    jets : set of str
        The names read from ``J`` (all other names are constant on a set-up).
    prefix : str
        Prefix of the names given to the hoisted subexpressions.
    seen : dict, optional
        Code -> name of the constants already computed (also by another function split
        into the same constants function): a repeated subexpression is computed once.

    Returns
    -------
    constants : list of (name, code)
        The constant assignments in evaluation order (parameters, constant temporaries,
        hoisted subexpressions).
    used : list of str
        The constant names the jet-dependent part reads.
    body : list of str
        The jet-dependent statements (jet reads, temporaries and the ``return``), one line
        each.
    """
    fn = ast.parse(source).body[0]
    if not isinstance(fn, ast.FunctionDef):  # pragma: no cover - generated input
        raise TypeError("split_function expects one function definition")
    args = [a.arg for a in fn.args.args if a.arg != "J"]
    dependent = set()
    constants: list[tuple[str, str]] = []
    counter = iter(range(10**6))
    seen = {} if seen is None else seen

    def is_constant(node: ast.AST) -> bool:
        return not any(isinstance(n, ast.Name) and n.id in dependent for n in ast.walk(node))

    class Hoist(ast.NodeTransformer):
        def visit(self, node: ast.AST) -> ast.AST:
            named = any(isinstance(n, ast.Name) for n in ast.walk(node))
            if isinstance(node, ast.BinOp | ast.UnaryOp) and named and is_constant(node):
                code = ast.unparse(node)
                if code not in seen:
                    seen[code] = f"{prefix}{next(counter)}"
                    constants.append((seen[code], code))
                return ast.Name(id=seen[code], ctx=ast.Load())
            return super().visit(node)

    body = []
    for stmt in fn.body:
        if isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Constant):
            continue  # the docstring
        if isinstance(stmt, ast.Assign):
            target = stmt.targets[0]
            if not isinstance(target, ast.Name):  # pragma: no cover - generated input
                raise TypeError("split_function expects assignments to names")
            value = stmt.value
            reads_jet = isinstance(value, ast.Subscript) and getattr(value.value, "id", "") == "J"
            if reads_jet or target.id in jets:
                dependent.add(target.id)
                body.append(ast.unparse(stmt))
                continue
            if is_constant(value):
                constants.append((target.id, ast.unparse(value)))
                seen.setdefault(ast.unparse(value), target.id)
                continue
            dependent.add(target.id)
        body.append(ast.unparse(Hoist().visit(stmt)))
    defined = set(seen.values()) | {name for name, _ in constants}
    read = {n.id for line in body for n in ast.walk(ast.parse(line)) if isinstance(n, ast.Name)}
    used = [a for a in args if a in read] + sorted(read & defined, key=_natural)
    unresolved = read - dependent - defined - set(args) - {"J"}
    if unresolved:  # pragma: no cover - generated input
        raise ValueError(f"unresolved names {sorted(unresolved)}")
    return constants, used, body


def _natural(name: str) -> tuple:
    """Sort key of generated names: prefix, then number (``x2`` before ``x10``)."""
    stem = name.rstrip("0123456789")
    return (stem, int(name[len(stem) :] or 0))


def set_up_kinematics_code(kinematics: list[str], jacobian: list[str], jets: set[str]) -> list[str]:
    """The source lines of ``aero_kinematics_constants(p, mu, spsi, cpsi, lam)`` (the
    jet-independent subexpressions of the generated ``aero_kinematics`` and
    ``aero_kinematics_jacobian`` on a set-up, computed once), ``aero_kinematics_from(J, C)``
    and ``aero_kinematics_jacobian_from(J, C)`` (the same values as the two functions, from
    the constants ``C`` of the first), given the two functions' source lines."""
    parts = []
    seen: dict[str, str] = {}
    for name, lines, prefix in (
        ("aero_kinematics", kinematics, "k"),
        ("aero_kinematics_jacobian", jacobian, "d"),
    ):
        parts.append((name, *split_function("\n".join(lines), jets, prefix, seen)))
    out = ["def aero_kinematics_constants(p, mu, spsi, cpsi, lam):"]
    out.append(
        '    """The jet-independent subexpressions of ``aero_kinematics`` and '
        "``aero_kinematics_jacobian``: ``C`` of ``aero_kinematics_from(J, C[0])`` and "
        '``aero_kinematics_jacobian_from(J, C[1])`` (computed once per set-up)."""'
    )
    assigned: dict[str, str] = {}
    for _name, constants, _used, _body in parts:
        for target, code in constants:
            if target in assigned:  # a parameter both functions read
                if assigned[target] != code:  # pragma: no cover - generated input
                    raise ValueError(f"{target} is assigned two values")
                continue
            assigned[target] = code
            out.append(f"    {target} = {code}")
    returned = ", ".join("(" + ", ".join(used) + ",)" for _n, _c, used, _b in parts)
    out += [f"    return {returned}", "", ""]
    for name, _constants, used, body in parts:
        out.append(f"def {name}_from(J, C):")
        doc = f"``{name}`` with the constants ``C`` of ``aero_kinematics_constants``."
        out.append(f'    """{doc}"""')
        out.append(f"    {', '.join(used)}, = C" if used else "    del C")
        out += [f"    {line}" for line in body] + ["", ""]
    return out
