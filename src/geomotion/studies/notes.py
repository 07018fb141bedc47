"""Modelling choices and errata, shown in the report (and mirrored in the README)."""

from __future__ import annotations

__all__ = ["MODELLING_CHOICES", "ERRATA"]

MODELLING_CHOICES: list[tuple[str, str]] = [
    (
        "Conventions",
        "dmetric[..., i, j, k] = ∂M_ij/∂q_k and christoffel[..., i, j, k] = Γⁱ_jk (contravariant "
        "index first); the geodesic equation is q̈ + Γ(q̇, q̇) = 0 and inverse dynamics "
        "τ = M q̈ + C q̇ = M A with the covariant acceleration A = q̈ + Γ(q̇, q̇).",
    ),
    (
        "Tangential–normal frame",
        "E = [e_t, e_n, …] is M-orthonormal with e_t = q̇/v; J = Eᵀ M, so JᵀJ = M and "
        "J A = (a_t, κ_g v², 0, …). For n = 2 the normal is positively oriented and κ_g is signed; "
        "for n > 2 e_n is the principal normal (κ_g ≥ 0) and the rest of the basis carries no "
        "acceleration, so the cost does not depend on its choice. At rest (v = 0, every start–stop "
        "endpoint) e_t is taken along A, the limit of the direction of motion.",
    ),
    (
        "Actuator effort and the everted metric",
        "Actuator inputs u act through τ = Bᵀu (B = I for joint torques). The effort is "
        "‖u‖² = τᵀWτ with W = (BᵀB)⁻¹, so IC_τ = ∫[a_t, κ_g v²] J W Jᵀ [a_t, κ_g v²]ᵀ dt; the "
        "dissertation's JJᵀ is the case W = I. The sphere's tangential thrusters have B = the "
        "surface frame diag(R cos lat, R), which makes its 'torque' cost the thrust² (= IC_F for "
        "m = 1); the gimbal's yaw/pitch motors have B = I.",
    ),
    (
        "Ellipse fields",
        "Metric ellipses are {δq : δqᵀMδq = 1} (unit kinetic energy velocities, the Tissot "
        "indicatrix). Everted ellipses are the accelerations reachable with unit effort, "
        "{A : Aᵀ M W M A = 1}; in the task plane they are pulled back through the inverse task "
        "Jacobian, which for the Minitaur is ∝ the dissertation's JJᵀ ellipses (major axis = cheap "
        "acceleration). Ellipses are scaled to the grid spacing for drawing.",
    ),
    (
        "Trajectory transcription",
        "Trajectories are C² piecewise-quintic Hermite curves; q, q̇, q̈ at the knots are the NLP "
        "variables (a fully actuated system is flat: the curve fixes the effort). The cost is "
        "integrated with 4 Gauss–Legendre nodes per interval (3 nodes cannot see one alternating "
        "acceleration mode), path constraints hold at every quadrature node and knot, and IPOPT "
        "uses the exact Hessian assembled from per-interval blocks. 'knots' counts time knots "
        "including both ends. Free passage times make each segment's duration a variable.",
    ),
    (
        "Path-length plans",
        "The 'pathlength' cost takes the shortest path (geodesic boundary-value problem between "
        "consecutive waypoints) and paces it with minimum ∫a_t² dt, a cubic in arc length. The "
        "path has corners at via points, so it stops there; segment durations, when free, are "
        "∝ √(segment length), the minimiser of Σ 12 Lᵢ²/Tᵢ³.",
    ),
    (
        "Minitaur leg",
        "Motor angles θ1, θ2 from the +x axis (counter-clockwise), hip at the origin; the toe lies "
        "on the bisector φ = (θ1+θ2)/2 at ρ = L1 cos ψ + √(L2² − L1² sin²ψ), ψ = (θ1−θ2)/2; knees "
        "outward (θ1 = φ + ψ). The convex kite keeps ψ ∈ [ψ_min, π/2] with ψ_min = 0.05 rad "
        "(ψ = 0 is the straight, singular leg); toe positions need ρ ∈ [√(L2²−L1²), ρ(ψ_min)]. "
        "Links are massless and the 0.73 kg mass sits at the toe, so M = m JᵀJ and geodesics are "
        "straight lines in the task plane.",
    ),
    (
        "Sphere and gimbal",
        "Coordinates (longitude/yaw, latitude/pitch) with M = mR² diag(cos² lat, 1); the poles, "
        "where the chart is singular, are excluded by a margin of 0.05 rad. The fig. 3.1 study "
        "moves from (−1.4, 0.1) to (1.4, 0.1) rad in 1 s, where the min-torque path is drawn "
        "toward the pole. From start latitudes above about 0.3 rad it lies slightly below the "
        "great circle instead (at rest, pitch acceleration costs the full torque and yaw only "
        "cos² lat of it); optimiser and full-dynamics baseline agree on both.",
    ),
    (
        "Prismatic leg (fig. 3.3)",
        "q = (θ, r), pivot at the origin, 1 kg at the tip, r ∈ [0.05, 10] m. The dissertation does "
        "not give its three task points; we use (1, 0), (0, 1), (−1, 0) m (on a circle about the "
        "pivot, so the joint-space spline is the semicircle the text describes), T = 1 s, with a "
        "free passage time at the middle point.",
    ),
    (
        "Racetrack (fig. 2.1)",
        "A unit point mass laps a track of two semicircles (R = 1 m) joined by straights in a "
        "fixed lap time. The 'linear' cost ∫(|a_t| + |κ|v²)dt = ∫(|dv/ds| + |κ|v) ds only "
        "rewards speeding up on the straights when L/R > 4π/(2π − 4) ≈ 5.5 (otherwise its optimum "
        "is constant speed), so the report uses L = 10 m to show the speed jumps of fig. 2.1c.",
    ),
    (
        "Two-link arm and user chains",
        "Joint i is the angle of link i relative to link i−1 (link 1 from the x axis), positive "
        "counter-clockwise; uniform rods by default (COM at L/2, I = mL²/12). Task-space "
        "endpoints use analytic inverse kinematics for two-link chains (elbow q2 > 0); longer "
        "chains take joint-space endpoints.",
    ),
    (
        "Tethered puck: frames and signs",
        "The anchor is at the origin; velocities are resolved in the tether frame at the instant "
        "the tether goes taut (fig. 5.4): r̂ from anchor to attachment point, θ̂ = ẑ × r̂, spin "
        "counter-clockwise positive. The tether angle ψ is the velocity's direction from the "
        "tether (the dissertation's '45° tether' is ψ = 45°, its inline '90°' tether ψ = 0); the "
        "offset α is the attachment→centre direction from the tether, counter-clockwise, so eq. "
        "5.13 holds with its printed sign.",
    ),
    (
        "Tethered puck: defaults",
        "R = 0.063 m is the radius the worked example implies (both printed spins round "
        "correctly only for R ∈ [0.0629971, 0.0630041] m); the dissertation gives no mass, so "
        "m = 0.1 kg (impulse results do not depend on it). L₀ = 1 m and k = 5·10⁴ N/m give "
        "ρ = 1000 for a 1 m/s approach on the 45° tether, the converged regime of fig. 5.5.",
    ),
    (
        "Spring tether",
        "A massless linear spring with a parallel dashpot acting only in tension; it is taut "
        "while the tension k s + c ṡ is positive, and solve_ivp terminal events (DOP853, "
        "rtol 1e-10) find both transitions. Unless a fixed c is given the dashpot is re-tuned at "
        "each contact to c = 2ζ(e)√(k m_eff) with the tension-termination ζ(e), so the requested "
        "restitution is realised. For `--model spring` the stiffness is set from ρ = "
        "√(k/m)L/v_θ (v = speed for an inline tether).",
    ),
    (
        "Non-ideal tether error",
        "The error is the slack-time position minus the ideal virtual-wall position; the "
        "estimate is the loop area (2T²/π²) times the Lie bracket with the angular-momentum "
        "tangential field. It matches the simulated tangential error to 0.2 % for short impacts "
        "but misses the radial curvature term −(v_θT)²/(2L₀), so it holds for small tether "
        "angles and short impacts, as fig. 5.14 says.",
    ),
    (
        "Jumping spider: frame, feet and start",
        "Ground y = 0, rear foot at the origin, jump toward +x; both feet start on the ground "
        "and never touch down again once lifted. α1 is the angle at the hip from the spring's "
        "line of action (rear foot → hip, extended) to the front leg; with the knee angle and "
        "the lengths fixed, both-feet-on-ground closes the triangle, so α1 fixes the foot "
        "spacing, the body's start and the aim angle. This is the only convention under which "
        "the stiff-limit vaulting boundary is exactly α1 = 90° (§6.5.4).",
    ),
    (
        "Jumping spider: legs and phases",
        "The massless rear leg pushes along the foot–hip line with P = kℓα2/(L1L2 sin α2) "
        "(virtual work); the massless pin-jointed front leg is a two-force member, so the vault "
        "is a rotation about the front foot and the leg force is the constraint force. Vaulting "
        "ends when the front reaction reaches zero or the rear leg is fully extended; the "
        "unsupported phase ends at full extension; flight is ballistic. Defaults: m = 0.1 kg, "
        "L1 = L2 = 82.5 mm, L3 = L1 + L2, α2 = 2.2 rad.",
    ),
    (
        "Non-dimensional stiffness ρ",
        "ρ = k/(m g (L1 + L2)) for the torsional knee spring k (N·m/rad): the torsional spring "
        "presents a linear stiffness k/(L1+L2)² at the leg's length scale, so "
        "ρ = ω_n²/(g/(L1+L2)); the initial push is ≈ 4.9ρ body weights.",
    ),
    (
        "Locomotors: one pipeline",
        "Every moving-base model is a set of elements (links or backbone points) whose body "
        "velocity is ζ_e = J_e(r)(ξ, ṙ); with the medium's element tensor C_e the Pfaffian "
        "𝓜 = Σ J_eᵀ C_e J_e is the kinetic-energy matrix (inertial media) or the dissipation "
        "matrix (viscous media). A = 𝓜_gg⁻¹ 𝓜_gr with ξ = −A ṙ (rows x, y, θ) and the reduced "
        "metric is 𝓜_rr − 𝓜_grᵀ A (eq. 4.7: kinetic energy or dissipated power per shape "
        "velocity). D_ij = −(∂_i A_j − ∂_j A_i) + [A_i, A_j], one 2-form per pair i < j.",
    ),
    (
        "Locomotor frames and joint angles",
        "α_j is the orientation of link j+1 minus that of link j (eqs. 4.38–4.40). Frames: com "
        "(centre of mass — of length for massless links — at the length-weighted mean "
        "orientation; the default of every system but the floating snake), middle (the "
        "floating snake's default), head, tail, link:K, link:K:start, link:K:end, and "
        "minimum-perturbation (built on a 41×41 grid over the shape range).",
    ),
    (
        "Three-link defaults",
        "Links of length 1 m. Floating snake: m = 1 kg, I = mL²/12. High-Re swimmers: each link "
        "an ellipse a = 0.45 L, b = a/9, neutrally buoyant (ρ_b = ρ = 1 kg/m², m = ρπab, "
        "I = m(a² + b²)/4); the 0.1 L gaps at the joints keep the coupled flow defined, and its "
        "links overlap beyond |α| ≈ 2.1, so every three-link shape range is ±2 rad. Low-Re "
        "swimmer: drag c = 1 N·s/m² per unit length, lateral/longitudinal ratio 2.",
    ),
    (
        "Serpenoid continua",
        "κ(s) = α1 sin(2πns/L) + α2 cos(2πns/L), n = 1, L = 1 m, with counter-clockwise-positive "
        "curvature and p(s) = ∫(cos θ, sin θ) (eq. A.9 is the mirror image). Integrals along s "
        "use 33 Chebyshev–Lobatto points with spectral integration (exponential convergence, "
        "tested); not an N-link approximation. Shape range ±8 rad/m. serpenoid-high-re is "
        "coupled: a 2-D planform of half-width 0.05√(1 − (2s/L − 1)²) m and ρ_b = 1 solved by the "
        "BEM as one deforming body; the polygon's O(h²) area change is cancelled by a uniform "
        "dilation so the fluid sees no source. fluid=strip gives slender-body (cross-flow) added "
        "mass instead — whose connection equals the low-Re serpenoid's when (μ + m_a)/μ = k.",
    ),
    (
        "Contact weighting (app. A.3.4)",
        "Drag per unit length is multiplied by exp(−aK²) (elbow-up) or exp(−a(|K| − 1)²) "
        "(elbow-down) with K = κ(s)/√(‖α‖² + α₀²) (eq. A.14 for sine/cosine modes), a = 4 by "
        "default; contact=normal is uniform. Eq. A.14 depends on the direction of α only, so it "
        "is discontinuous at the straight shape and optimal gaits of sharp contact pinched "
        "through it (a = 8: 500 SLSQP steps, no convergence); α₀ = 0.5 rad/m (parameter "
        "contact_scale) blends contact to uniform near it. The elbow-down |K| "
        "is smoothed to √(K² + ε²), ε = 0.05 (parameter smoothing; 0 keeps eq. A.13's corner): "
        "the corner where the curvature changes sign gives the discretised connection "
        "derivative jumps along radial lines of shape space, which cut the Magnus integrator "
        "to 2nd order and made one optimal gait take minutes; smoothed, 4th order returns "
        "(tested) and displacements change by about 1.5 %.",
    ),
    (
        "Coupled potential flow",
        "Direct boundary-element method (Green's identity) with constant-strength straight panels, "
        "exact panel integrals and midpoint collocation; fluid energy −½ρ∮φ∂φ/∂n. 96 panels per "
        "link (error 1.4·10⁻³ on a single a/b = 9 ellipse, second order). The connection is "
        "tabulated on a 25×25 shape grid (cached in ~/.cache/geomotion/connections or "
        "$GEOMOTION_CACHE) and interpolated by cubic tensor splines, whose derivatives give D; the "
        "spline's error against the BEM at 16 cell centres is reported "
        "(connection_interpolation_error, 3.0e-4 relative for the coupled three-link swimmer).",
    ),
    (
        "Boundary panels",
        "panels is one count for every link: the same number of vertices on each ellipse, "
        "evenly spaced in its parameter angle (crowded at the tips of slender links); below 16 "
        "panels a slender ellipse is too crude a polygon to trust. Doubling the panels divides "
        "the change of the connection by about 4 (second order).",
    ),
    (
        "Spring-model bounce fields",
        "Every post-impact field of bounce --model spring is the simulation's own, each angle "
        "from its post-impact velocities by the impulse model's definitions. ρ = √(k/m)·L/v_θ "
        "uses v_θ = speed·|sin ψ| (the speed for an inline tether): the stiffness is "
        "discontinuous at ψ = 0 and a tether a hair off inline is refused.",
    ),
    (
        "Vault/aim boundary",
        "α1* is unique because the initial rear-foot reaction changes sign at most once in α1 on "
        "(90°, 180°); a root beyond the admissible angles is reported as absent, not clipped.",
    ),
    (
        "Attainment of fixed-base optima",
        "A plan is not attained when its path comes within 1e-3 (relative) of a path-constraint "
        "bound, or crosses it, where the mass matrix is singular (λ_min/λ_max ≤ 1e-14): the "
        "Minitaur with psi_max = π presses on its fold, and the cost's infimum is not attained.",
    ),
    (
        "Minimum-perturbation coordinates",
        "The frame pose h(r) = (p, φ) minimises ∫‖A'‖² over the shape range, with the exact "
        "transformation A'^θ = A^θ − ∇φ, A'^xy = R(−φ)(A^xy + p^⊥A^θ − ∇p). Rotation first (a "
        "Neumann Poisson problem, φ = 0 at the grid centre), then the translation as the exact "
        "affine least-squares problem (Hatton & Choset linearise it), both on the grid by sparse "
        "least squares. The grid pose (41×41) is interpolated by a quintic spline h(r), and the "
        "connection in that frame is evaluated exactly from the model's and the spline's own "
        "derivatives (ShiftedConnection): every displacement is exact for the frame returned, "
        "conjugated from the model's own frame by h at the gait's start. The frame's distance "
        "from the continuum minimiser is estimated by solving again on every other node and "
        "reported (frame_pose_error_translation, frame_pose_error_rotation).",
    ),
    (
        "Paced gaits and gait costs",
        "A paced gait is N waypoints evenly spaced in time over a period T, joined by the "
        "trigonometric interpolant, so waypoints and Fourier series are the same object (exact "
        "conversions). τ = M r̈ + C ṙ in the reduced metric; costs use the periodic trapezoid rule "
        "(spectrally accurate). geomotion displacement reports them for the gait paced at "
        "constant phase rate over a unit period.",
    ),
    (
        "Gait optimisation (§4.6)",
        "N waypoints evenly in time (default 16), trigonometric interpolant. Objective: "
        "efficiency |g|/cost or displacement |g| of the 4th-order Magnus displacement (4 steps per "
        "waypoint); x/y: the norm of the translation with zero net rotation, θ: the rotation. "
        "Exact gradients (chain rule through ξ = −A(r)ṙ, the Magnus terms, SE(2) exponentials and "
        "the ordered product; CasADi AD for ∂‖τ‖²), SLSQP; curve inside the shape range typed "
        "(never shrunk) and star-shaped about its centroid. Every reported number is that of the "
        "returned gait by the displacement command's own function (adaptive Magnus, rtol 1e-10). "
        "The waypoints are doubled from each optimum until the exact objective changes by less "
        "than tol (1e-4) or 32 waypoints (at most 64) are reached; the last change is the "
        "reported discretisation error. objective=stokes maximises the Stokes estimate ∬D/cost "
        "(eqs. 4.18–4.19, gradient by the boundary integral, no rotation constraint). "
        "method=soap-bubble runs the flow of eq. 4.16 instead (bounds by projection, zero net "
        "rotation by a penalty); an unsettled flow is reported as not converged.",
    ),
    (
        "Metric as a surface in ℝ³ (fig. 4.12b)",
        "Grid nodes relaxed in ℝ³ so that springs (edges and both diagonals) take their metric "
        "lengths, plus a weak bending term (weight 0.05) that removes the free folds of a spring "
        "sheet and picks the least-bent near-isometric surface (the embedding of an open patch "
        "is not unique). Levenberg–Marquardt with exact derivatives and a banded Cholesky solve, "
        "coarse to fine from a multidimensional-scaling start; pose: centred, mean normal +z, α1 "
        "along +x, dome up.",
    ),
    (
        "Contact-weighted snake study (app. A.4–A.5)",
        "Each optimum starts from a clockwise circle of 3/8 of the shape box, 16 waypoints; a "
        "maximum-displacement optimisation SLSQP does not converge in (the problem is "
        "multimodal) starts again from circles of 2/8 and 4/8 of the box, and the furthest "
        "converged optimum is kept (else the first, and claims resting on it are undecided). Fig. "
        "A.5 is drawn for the fixed curvature bound ±8 rad/m and for ±8n rad/m (the same bending "
        "angle per wave); the dissertation does not say which it held. Fig. A.4 draws D_x "
        "(minimum perturbation) over the cartographic map of the power metric, each panel scaled "
        "by its own max |D_x|.",
    ),
    (
        "Empirical models (ch. 7)",
        "A is fitted by Gaussian-kernel local-linear regression of ξ on α̇ around each grid node "
        "(kernel width = grid spacing); M_p from P²dt² = dαᵀM_p dα the same way (eqs. 7.4–7.6), "
        "eigenvalues floored at 10⁻³ of the median so it stays positive definite. The CMU data "
        "are unavailable: the shipped data (and geomotion fit's default) are SYNTHETIC test "
        "motions of serpenoid-low-re with 2 % noise. The cartographic map relaxes the grid as "
        "springs of metric rest length (sparse least squares, exact Jacobian).",
    ),
    (
        "Pacing a fixed gait (fig. 4.11)",
        "The phase rate u(φ) is optimised at fixed period; along the fixed curve "
        "τ = u u′ Mγ′ + u²(Mγ″ + Γ̃(γ′, γ′)), so ∫‖τ‖² dt needs only M and ∂M on the curve. 128 "
        "nodes, u linear between them, midpoint rule, IPOPT with the exact Hessian. The "
        "path-length cost does not depend on the pacing; its pacing is constant metric speed.",
    ),
    (
        "Gaits and displacement",
        "Gaits are closed curves over the phase t ∈ [0, 1); a circle starts at (c1 + R, c2) and "
        "runs counter-clockwise unless --clockwise. Exact displacement: DOP853 on SE(2), rtol "
        "1e-10. Stokes: ∬D over the cone from the gait's centroid (valid in any dimension; the "
        "region integral in the plane, winding-weighted if the gait crosses itself). Path length: "
        "∫√(γ'ᵀMγ')dt for a cycle of unit duration.",
    ),
    (
        "URDF robots: dynamics and gravity",
        "adam-robotics gives M(q) (CRBA), C q̇ and g(q) (RNEA) as CasADi functions with the base "
        "held fixed (identity pose, zero twist; the joint block of its floating-base model), so "
        "the NLP's derivatives are exact; Pinocchio, loading the original URDF and locking "
        "joints itself, checks them to 1e-10 in the tests. Gravity is (0, 0, −9.81) m/s² in the "
        "URDF's root frame unless given (adam's default is 9.80665). The geometry is inertial; "
        "the torque cost is ∫‖τ‖² with τ = M q̈ + C q̇ + g(q); without gravity ∫‖τ‖² = IC_τ.",
    ),
    (
        "URDF robots: joints, locks and limits",
        "The coordinates are the movable joints from the root link to the tip link in tree "
        "order; every other movable joint is locked (at 0 or the given value) by folding its "
        "motion into a fixed origin. Mimic joints on the chain are refused unless locked, "
        "floating and planar ones refused; a continuous joint is revolute without position "
        "limits. A <limit> with lower = upper means no position limit, velocity or effort 0 "
        "means none. Position limits bound the knots (and every quadrature node if the optimum "
        "crosses one between knots); velocity limits bound the knots and every quadrature "
        "node — at the knots alone the optimum zigzags between them.",
    ),
    (
        "URDF robots: tip targets",
        "A tip position is resolved before the plan by the joint solution nearest the home pose "
        "within the joint limits (IPOPT); a target farther from the first joint than the sum of "
        "the distances between consecutive joints is refused as beyond reach, one within reach "
        "but not attainable inside the limits with the nearest miss.",
    ),
]

ERRATA: list[tuple[str, str]] = [
    (
        "Eq. (2.2), sign",
        "Torque-free motion is q̈ = −M⁻¹ C(q, q̇) q̇, not +M⁻¹ C q̇ (it follows from (2.1) with "
        "τ = 0). Test: tests/geometry (geodesics have zero inverse-dynamics force).",
    ),
    (
        "Eq. (2.4), stray square",
        "The curve energy is ε = ∫ α̇ᵀ M α̇ dt (the printed α̇ᵀ M α̇² has a spurious square).",
    ),
    (
        "Eq. (2.6), sign and indices",
        "The geodesic equation is q̈ⁱ + Γⁱ_jk q̇ʲ q̇ᵏ = 0 with Γⁱ_jk = ½ M⁻¹_il (∂_k M_lj + "
        "∂_j M_lk − ∂_l M_jk) (eq. 2.7 with the contravariant index l); the printed minus sign "
        "gives curves that are not great circles on the sphere. Test: great circles and energy "
        "conservation in tests/geometry/test_geodesic.py.",
    ),
    (
        "Eqs. (2.13), (2.16), normalisation",
        "The tangential component of J q̇ is the speed v = √(q̇ᵀMq̇) = √(2𝒯), not 2√𝒯; only "
        "then is JᵀJ = M (and IC_F = ∫AᵀMA). Equivalently J = Eᵀ M for an M-orthonormal frame E. "
        "Test: JᵀJ = M and J q̇ = (v, 0) in tests/geometry/test_frame.py.",
    ),
    (
        "Eq. (2.17), sign and references",
        "(a_t, a_n) = J (q̈ + Γ(q̇, q̇)), with a plus sign; the text's '(5.16)' means (2.16) and "
        "'the geodesic equation (2.9)' means (2.6) (also in §2.1 and eq. (3.10)'s text).",
    ),
    (
        "Eq. (3.1), the bias term",
        "τ = M(q̈ − c(q̇)) holds with c(q̇) = −Γ(q̇, q̇); we write τ = M(q̈ + Γ(q̇, q̇)) = M A. "
        "Then τ = Jᵀ(a_t, κ_g v²) (3.3) and ‖τ‖² = F_tnᵀ JJᵀ F_tn (3.5) hold exactly. Test: the "
        "hypothesis identity ∫‖τ‖²dt = IC_τ over random systems and trajectories.",
    ),
    (
        "Eq. (3.6) for non-joint actuators",
        "JJᵀ is the everted metric for joint-torque effort only; for inputs u with τ = Bᵀu the "
        "effort form is J W Jᵀ with W = (BᵀB)⁻¹ (the sphere's tangential thrusters).",
    ),
    (
        "§3.4, torque reduction factor",
        "'Reduces the overall torque squared requirement by 1.6' and, in the same section, "
        "'about 60 %' disagree at the printed precision: 60 % is a factor 1/0.60 = 1.67. "
        "Ours is 1.66 (a ratio of 0.603), so the factor should read 1.7 (1.6 is 1.66 truncated). "
        "Test: test_minitaur_reduction_factor_matches_the_60_percent_statement.",
    ),
    (
        "Figure references in ch. 2–3",
        "'Fig. 4.2 (a)–(d)' in §2.3 and §3.3 refers to Fig. 3.1 (a)–(d).",
    ),
    (
        "Eq. (5.8), energy change",
        "ΔKE = ½ Δᵀ M (ẋ⁻ + ẋ⁺) = −½(1 − e²) m_eff u², not ½ ΔᵀMΔ. Test: "
        "test_eq_5_8_as_printed_is_not_the_energy_change.",
    ),
    (
        "Eq. (5.15), restitution",
        "Newton restitution is e = −u⁺/u⁻ on the attachment point's velocity along the tether, "
        "not the ratio of centre velocities (the worked example itself has a v_r ratio 0.447 ≠ "
        "0.66). Test: test_eq_5_15_on_the_centre_velocity_is_not_newton_restitution.",
    ),
    (
        "Eq. (5.26), coordinate change",
        "(v_r⁺, φ̇⁺) = Ĵ(−e q̇₁, q̇₂); as printed (pre-impact state on the left, +e q̇₁) it is the "
        "identity for an elastic tether. Test: test_coordinate_change_route_is_newton_restitution.",
    ),
    (
        "Eq. (5.31), damping",
        "c = 2ζ√(k m_eff), not ζ√(km); as printed the simulated restitution misses 0.66 by more "
        "than 0.1. Test: test_eq_5_31_erratum_in_the_full_model.",
    ),
    (
        "Eq. (5.30), tension-only termination",
        "A rope goes slack when k s + c ṡ = 0, before the stretch returns to zero: "
        "e = exp(−ζ/√(1−ζ²)·atan2(2ζ√(1−ζ²), 2ζ² − 1)), so e = 0.66 needs ζ = 0.1442, not "
        "0.1311. Test: test_tension_termination_closed_form.",
    ),
    (
        "Eq. (5.36), bracket sign",
        "The bracket is v_r v_θ (y, −x)/r², consistent with eq. 5.35. Test: "
        "test_bracket_formula_against_eq_5_35_by_finite_differences.",
    ),
    (
        "Eq. (5.14), exit angle",
        "arctan(v_r/v_θ) is measured from the virtual wall and loses the quadrant; from the "
        "tether line it is atan2(v_θ, v_r). Test: "
        "test_exit_angle_is_measured_from_the_tether_line.",
    ),
    (
        "§5.6 worked example",
        "With e = 0.66 the post-impact v_r is 0.4467 (0.45 rounded, printed 0.44), and a positive "
        "φ̇ with Δv_r < 0 needs sin α < 0 under eq. 5.13. Tests: "
        "test_worked_example_to_printed_precision, test_sign_convention_of_the_worked_example.",
    ),
    (
        "Fig. 5.13, loop order",
        "The loop 'translation, rotation, −rotation, −translation' cancels; the bracket loop is "
        "X, Y, −X, −Y. Test: test_loop_x_y_minus_x_minus_y_moves_by_the_bracket.",
    ),
    (
        "Eq. (6.2), initial front reaction",
        "As printed, F_R = (m(ÿx + g) − mẍy)/L adds g to ÿx and is not dimensionally "
        "consistent; moments about the rear foot give F_R = m((ÿ + g)x − ẍy)/L with (x, y) the "
        "body relative to the rear foot and L the foot spacing. Test: tests/jumping (the sign "
        "of F_R matches the first simulated phase).",
    ),
    (
        "Eq. (6.1), stiffness ratio",
        "ρ = k/(m g L) is dimensionless only for a linear spring; for the torsional knee spring "
        "it is ρ = k/(m g (L1 + L2)). Test: tests/jumping (ρ is unit-invariant).",
    ),
    (
        "Eq. (4.40), misprinted entry",
        "Row 2 of the link-3 Jacobian has its L/2 in the α̇1 column; it belongs in the α̇2 column "
        "(link 3 moves with α2 only). Test: tests/locomotion/test_chains.py checks eqs. "
        "4.38–4.39 and the corrected 4.40 against the derived Jacobians.",
    ),
    (
        "Eq. (4.3), off-diagonal sign",
        "With ξ = −A ṙ and zero momentum the coupling block is +I A (and (IA)ᵀ = AᵀI), as eqs. "
        "4.6–4.7 use it, not −I A. Test: the floating snake against an independent Lagrangian "
        "simulation (tests/locomotion/test_displacement.py).",
    ),
    (
        "Eq. (4.4), sign of the curl",
        "For ξ = −A ṙ the net displacement is ∮−A dr ≈ ∬(−curl A + [A1, A2]), as eq. A.2 has "
        "it; eq. 4.4 writes +dA. Test: the Stokes error vanishes like the cube of the amplitude.",
    ),
    (
        "Eqs. (A.3)–(A.5), drag integrals",
        "Integrating per-length drag along a link of length L gives F_x = cLζx, F_y = kcLζy, "
        "M = kcL³ζθ/12; the printed integrands carry an extra L over [−L, L] and a 2/3 factor "
        "that belongs to half-length links. Test: the link tensor against a fine numerical "
        "integration of resistive force theory.",
    ),
    (
        "Eq. (A.8), connection",
        "0 = ω_g ξ + ω_r α̇ gives ξ = −ω_g⁻¹ω_r α̇, so A = ω_g⁻¹ω_r (the printed A includes α̇ and "
        "a second minus sign). Test: −A ṙ makes the net drag force and moment vanish.",
    ),
    (
        "Eq. (4.14), pointwise gait cost",
        "C_i = ∫(‖τ‖²)^¼ dt is time-scale invariant but concave in ‖τ‖: coasting along geodesics "
        "with near-impulsive turns of duration ε costs ∝ √ε, so its infimum over pacings is zero "
        "and an optimizer on it converges to nothing physical. The mean-effort form "
        "C_ii = T^¾(∫₀ᵀ‖τ‖²dt)^¼ (the time to run the gait at unit mean-square torque) is also "
        "invariant and grows without bound on the same family; use C_ii to optimise. Test: "
        "tests/locomotion/test_gait_costs.py (a coast-and-kick family).",
    ),
    (
        "Eq. (4.17), normalisation",
        "Factoring 1/C out of eq. 4.16, ∇(g/C) = (1/C)∇g − (g/C²)∇C, leaves ∇g − (g/C)∇C; eq. "
        "4.17 keeps (g/C²). Test: at the soap-bubble flow's equilibrium ∇g balances (g/C)∇C "
        "(tests/locomotion/test_gait_optimizer.py).",
    ),
    (
        "Eq. (7.4), cross term",
        "The metric's cross term is c·dα1·dα2 (dαᵀM_p dα with M_p = [[a, c/2], [c/2, b]]), not "
        "c(dα1²)(dα2²); eqs. 7.5–7.6 multiply the columns [dα1², dα1dα2, dα2²] by [a, c, b] (the "
        "printed [a, b, c] does not match them); and eq. 7.3's 'path length weighted by M_p' is "
        "E = ∫√(dαᵀM_p dα), not its square. Test: tests/empirical (exact recovery of a known "
        "metric).",
    ),
    (
        "Eq. (A.13), elbow-down cases",
        "The two branches are swapped: for K < 0 the peak must sit at K = −1, so both read "
        "exp(−a(|K| − 1)²); the isolated value 0 at K = 0 is dropped (measure zero). Test: the "
        "elbow-down snake keeps the mirror symmetry D_x(−r) = D_x(r).",
    ),
]
