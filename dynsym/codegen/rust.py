"""A standalone Rust simulator (std only): the right-hand side with common subexpressions
once and the mass matrix solved per call by LU with partial pivoting, a Dormand-Prince
5(4) stepper with error control that lands on each output time, and a ``main`` writing
the trajectory as CSV: ``rustc -O sim.rs -o sim && ./sim [t_end] > traj.csv`` (the
constants without a value first, each required: ``./sim c [t_end]``).

Examples
--------
>>> import dynsym
>>> model = dynsym.parse("constants k = 4\\ncoordinates x\\nframe N\\npoint O\\n"
...                      "point P = O + x*N.x\\nparticle P, mass 1\\nspring P, O: k\\n"
...                      "initial x = 1, x' = 0")
>>> source = rust_program(Program.of(model))
>>> "fn rhs(t: f64, y: &[f64; N], p: &[f64; NP]) -> [f64; N]" in source
True
"""

from __future__ import annotations

from sympy.printing.precedence import PRECEDENCE, precedence
from sympy.printing.rust import RustCodePrinter

from .layout import ERROR_WEIGHTS, NODES, STAGES
from .program import Program


class _Printer(RustCodePrinter):
    """sympy's Rust printer with every number a float (``2_f64``), integer powers by
    ``powi`` and the unit step as an ``if`` expression."""

    def _print_Integer(self, expr):
        return f"{expr.p}_f64"

    def _print_Pow(self, expr):
        if expr.exp.is_Integer:
            base = self._print(expr.base)
            if not expr.base.is_Symbol:
                base = f"({base})"
            n = int(expr.exp)
            return f"{base}.recip()" if n == -1 else f"{base}.powi({n})"
        return super()._print_Pow(expr)

    def _print_Mul(self, expr):
        # sympy's own drops the brackets of a sum factor next to a real symbol
        coeff, factors = expr.as_coeff_mul()
        body = "*".join(f"({self._print(f)})" if precedence(f) < PRECEDENCE["Mul"]
                        else self._print(f) for f in factors)
        if coeff == 1:
            return body
        if coeff == -1:
            return f"-{body}"
        return f"{self._print(coeff)}*{body}" if factors else self._print(coeff)

    def _print_Heaviside(self, expr):
        x = self._print(expr.args[0])
        return f"(if {x} < 0.0 {{ 0.0 }} else if {x} == 0.0 {{ 0.5 }} else {{ 1.0 }})"


STEPPER = r"""
fn solve(m: &mut [[f64; SIZE]; SIZE], f: &mut [f64; SIZE]) {
    for c in 0..SIZE {
        let mut pivot = c;
        for r in c + 1..SIZE {
            if m[r][c].abs() > m[pivot][c].abs() { pivot = r; }
        }
        m.swap(c, pivot);
        f.swap(c, pivot);
        for r in c + 1..SIZE {
            let k = m[r][c] / m[c][c];
            for j in c..SIZE { m[r][j] -= k * m[c][j]; }
            f[r] -= k * f[c];
        }
    }
    for r in (0..SIZE).rev() {
        let mut s = f[r];
        for j in r + 1..SIZE { s -= m[r][j] * f[j]; }
        f[r] = s / m[r][r];
    }
}

/// One Dormand-Prince 5(4) step of size h: the new state and the scaled error norm.
fn step(t: f64, y: &[f64; N], h: f64, p: &[f64; NP]) -> ([f64; N], f64) {
    let mut k = [[0.0f64; N]; 7];
    k[0] = rhs(t, y, p);
    let mut stage = [0.0f64; N];
    for s in 1..7 {
        for i in 0..N {
            let mut sum = 0.0;
            for j in 0..s { sum += A[s][j] * k[j][i]; }
            stage[i] = y[i] + h * sum;
        }
        k[s] = rhs(t + C[s] * h, &stage, p);
    }
    let y_new = stage;
    let mut norm = 0.0;
    for i in 0..N {
        let mut err = 0.0;
        for s in 0..7 { err += E[s] * k[s][i]; }
        let scale = ATOL + RTOL * y[i].abs().max(y_new[i].abs());
        norm += (h * err / scale).powi(2);
    }
    (y_new, (norm / N as f64).sqrt())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mut p = P;
    for (k, (index, missing, not_a_number)) in ARGUMENTS.iter().enumerate() {
        if args.len() <= k + 1 { eprintln!("{}", missing); std::process::exit(2); }
        match args[k + 1].parse::<f64>() {
            Ok(value) if value.is_finite() => p[*index] = value,
            _ => { eprintln!("{}", not_a_number); std::process::exit(2); }
        }
    }
    let given = ARGUMENTS.len() + 1;
    if args.len() > given + 1 { eprintln!("{}", TOO_MANY); std::process::exit(2); }
    let t_end: f64 = if args.len() > given {
        match args[given].parse::<f64>() {
            Ok(value) if value > 0.0 && value.is_finite() => value,
            _ => { eprintln!("{}", BAD_T_END); std::process::exit(2); }
        }
    } else { T_END };
    let mut y = Y0;
    let mut t = 0.0f64;
    let mut h = 1e-3f64.min(t_end / 100.0);
    println!("{}", HEADER);
    let row = |t: f64, y: &[f64; N]| {
        let cells: Vec<String> = y.iter().map(|v| format!("{:e}", v)).collect();
        println!("{:e},{}", t, cells.join(","));
    };
    row(t, &y);
    for i in 1..SAMPLES {
        let target = t_end * i as f64 / (SAMPLES - 1) as f64;
        while t < target {
            let h_try = h.min(target - t);
            let (y_new, err) = step(t, &y, h_try, &p);
            if !err.is_finite() { eprintln!("the state is no longer finite at t = {}", t); std::process::exit(1); }
            if err <= 1.0 {
                t = if target - t - h_try <= 1e-14 * target.abs() { target } else { t + h_try };
                y = y_new;
            }
            let factor = if err == 0.0 { 10.0 } else { (0.9 * err.powf(-0.2)).clamp(0.2, 10.0) };
            h = h_try * factor;
            if h < 1e-14 { eprintln!("step size too small at t = {}", t); std::process::exit(1); }
        }
        row(t, &y);
    }
}
"""


def _array(values) -> str:
    return "[" + ", ".join(f"{float(v)!r}_f64" for v in values) + "]"


def rust_program(program: Program) -> str:
    """The Rust source of ``program``."""
    s, printer = program.system, _Printer()
    n, size = s.n_coordinates, s.mass_matrix.rows
    replacements, rates, mass, forcing = program.reduced()
    lines = ["// " + line for line in program.header] + [
        "#![allow(unused_variables, unused_parens, non_upper_case_globals)]",
        "#[allow(unused_imports)]\nuse std::f64::consts::PI;\n",
        f"const N: usize = {2 * n};", f"const NQ: usize = {n};",
        f"const SIZE: usize = {size};", f"const NP: usize = {max(len(s.parameters), 1)};",
        f"const P: [f64; NP] = {_array(program.stored_parameters or (0.0,))};",
        f"const Y0: [f64; N] = {_array(program.initial)};",
        f"const T_END: f64 = {program.t_end!r};", f"const SAMPLES: usize = {program.samples};",
        f"const RTOL: f64 = {program.rtol!r};", f"const ATOL: f64 = {program.atol!r};",
        f'const HEADER: &str = "{program.csv_header}";',
        f'const BAD_T_END: &str = "{program.bad_t_end}";',
        f'const TOO_MANY: &str = "{program.too_many}";',
        "/// The constants the command line gives: (index in P, message without it, message",
        "/// when it is not a finite number).",
        "const ARGUMENTS: [(usize, &str, &str); "
        f"{len(program.arguments)}] = [" + ", ".join(
            f'({i}, "{program.missing(k)}", "{program.not_a_number(k)}")'
            for k, i in enumerate(program.arguments)) + "];",
        f"const C: [f64; 7] = {_array(NODES)};",
        "const A: [[f64; 6]; 7] = [\n" + "".join(f"    {_array(row)},\n" for row in STAGES)
        + "];",
        f"const E: [f64; 7] = {_array(ERROR_WEIGHTS)};\n",
        "/// y' at time t: y in the state order, p in the parameter order (see the top).",
        "fn rhs(t: f64, y: &[f64; N], p: &[f64; NP]) -> [f64; N] {"]
    lines += [f"    let {v} = y[{i}];" for i, v in enumerate(s.state)]
    lines += [f"    let {v} = p[{i}];" for i, v in enumerate(s.parameters)]
    lines += [f"    let {name} = {printer.doprint(value)};" for name, value in replacements]
    lines.append("    let mut m = [[0.0f64; SIZE]; SIZE];")
    lines += [f"    m[{i // size}][{i % size}] = {printer.doprint(e)};"
              for i, e in enumerate(mass) if e != 0]
    lines.append("    let mut f = [0.0f64; SIZE];")
    lines += [f"    f[{i}] = {printer.doprint(e)};" for i, e in enumerate(forcing) if e != 0]
    lines.append("    solve(&mut m, &mut f);")
    lines.append("    let mut dy = [0.0f64; N];")
    lines += [f"    dy[{i}] = {printer.doprint(e)};" for i, e in enumerate(rates)]
    lines.append("    dy[NQ..].copy_from_slice(&f[..NQ]);")
    lines.append("    dy\n}")
    return "\n".join(lines) + STEPPER
