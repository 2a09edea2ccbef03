//! Presets: the report's parameter tables, written as printed (US units, converted to
//! SI once here), with the table and row cited and known slips corrected (NOTES.md).
//! Presets are starting points: every row can be overridden by a scenario.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::exceedance::VehicleClass;
use crate::input::{Obj, Range};
use crate::units::{Quantity, INCH, KIP, LBF, LB_PER_IN, LB_S2_PER_IN, LB_S_PER_IN};

/// Standard gravity in in/s² as the report uses it (Table 4-2 weights → masses).
pub const G_IN_S2: f64 = 386.09;

/// One vehicle/track parameter set for the 4-DOF model: the rows of Table 4-2, SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Table42 {
    /// WCAR, weight of car body and cargo, N.
    pub wcar: f64,
    /// WTRF, weight of truck frame (bolster), N (not used by the 4-DOF equations).
    pub wtrf: f64,
    /// WSF, weight of side frame, N (not used by the 4-DOF equations).
    pub wsf: f64,
    /// WAXLE, weight of axle, N (not used: MA is the wheelset mass).
    pub waxle: f64,
    /// WHL, weight of wheel, N (not used: MA is the wheelset mass).
    pub whl: f64,
    /// WRT, effective weight of rail, N.
    pub wrt: f64,
    /// WTB, effective weight of tie/ballast, N.
    pub wtb: f64,
    /// KZ, spring group vertical stiffness, N/m.
    pub kz: f64,
    /// KEH, wheel/rail contact tangent stiffness at `fref`, N/m.
    pub keh: f64,
    /// KRR, rail/tie tangent stiffness at `fref`, N/m.
    pub krr: f64,
    /// KTT, tie/ballast stiffness, N/m (linear).
    pub ktt: f64,
    /// FSNUB, spring group snubbing (Coulomb) force, N.
    pub fsnub: f64,
    /// CH, wheel/rail damping, N·s/m.
    pub ch: f64,
    /// CR, rail/tie damping in compression, N·s/m.
    pub cr: f64,
    /// Rail/tie damping in extension over CR (Table 4-2 footnote: 1/5).
    pub cr_extension_ratio: f64,
    /// CT, tie/ballast damping, N·s/m.
    pub ct: f64,
    /// LBA, side frame lateral separation, m.
    pub lba: f64,
    /// G, effective gauge, m.
    pub gauge: f64,
    /// RWHL, wheel tread radius, m.
    pub rwhl: f64,
    /// EIRAIL, rail bending rigidity, N·m² (printed as lb/in², read as lb·in²).
    pub eirail: f64,
    /// MA, wheelset effective mass, kg.
    pub ma: f64,
    /// FST, static wheel vertical load, N.
    pub fst: f64,
    /// The load at which KEH and KRR are tangent stiffnesses (the printed FST), N.
    /// The nonlinear constants K_H = KEH/fref^(1/3) and K_r = KRR/fref^(1/2) follow from it;
    /// changing FST alone keeps them (same wheel, same track), as for the empty car.
    pub fref: f64,
}

/// The derived rows Table 4-2 prints (asterisked: under the static wheel load).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Table42Derived {
    /// DELZR, rail deflection, m.
    pub delzr: f64,
    /// DELZT, tie/ballast deflection, m.
    pub delzt: f64,
    /// DELZH, wheel/rail contact approach, m.
    pub delzh: f64,
    /// KTR, track structure overall stiffness, N/m.
    pub ktr: f64,
}

/// A parameter row: scenario key, report label, quantity, allowed SI range.
pub struct Row {
    pub key: &'static str,
    pub label: &'static str,
    pub quantity: Quantity,
    pub range: Range,
}

// Allowed ranges shared by the parameter tables (SI): weights, stiffnesses, dampings,
// vehicle lengths.
pub(crate) const W: Range = Range::new(1e-3, 1e9);
pub(crate) const POS_K: Range = Range::new(1e-3, 1e13);
pub(crate) const NONNEG_C: Range = Range::new(0.0, 1e10);
pub(crate) const LEN: Range = Range::new(1e-3, 100.0);

/// A parameter table whose rows can be overridden one by one from a scenario.
pub trait ParamTable {
    /// The rows in print order.
    const ROWS: &'static [Row];

    /// Mutable access to a row by key.
    fn field_mut(&mut self, key: &str) -> Option<&mut f64>;

    /// A row's value by key.
    fn field(&self, key: &str) -> Option<f64>;

    /// Applies overrides of any row from a scenario object.
    fn apply_overrides(&mut self, obj: &mut Obj<'_>) -> Result<()> {
        for row in Self::ROWS {
            if let Some(v) = obj.q_opt(row.key, row.quantity, row.range)? {
                if let Some(slot) = self.field_mut(row.key) {
                    *slot = v;
                }
            }
        }
        Ok(())
    }
}

/// Declares a table's rows (key, label, quantity, range) once, for `ParamTable`.
macro_rules! param_table {
    ($ty:ident, $rows:ident, $doc:expr; $($key:ident, $label:expr, $q:ident, $range:expr;)*) => {
        #[doc = $doc]
        pub const $rows: &[$crate::presets::Row] = &[$($crate::presets::Row { key: stringify!($key), label: $label, quantity: $crate::units::Quantity::$q, range: $range }),*];

        impl $crate::presets::ParamTable for $ty {
            const ROWS: &'static [$crate::presets::Row] = $rows;
            fn field_mut(&mut self, key: &str) -> Option<&mut f64> {
                match key { $(stringify!($key) => Some(&mut self.$key),)* _ => None }
            }
            fn field(&self, key: &str) -> Option<f64> {
                match key { $(stringify!($key) => Some(self.$key),)* _ => None }
            }
        }
    };
}
pub(crate) use param_table;

param_table! {
    Table42, TABLE42_ROWS, "The rows of Table 4-2 in print order, for overrides and display.";
    wcar, "WCAR weight of car body and cargo", Force, W;
    wtrf, "WTRF weight of truck frame (bolster)", Force, Range::new(0.0, 1e9);
    wsf, "WSF weight of side frame", Force, Range::new(0.0, 1e9);
    waxle, "WAXLE weight of axle", Force, Range::new(0.0, 1e9);
    whl, "WHL weight of wheel", Force, Range::new(0.0, 1e9);
    wrt, "WRT effective weight of rail", Force, W;
    wtb, "WTB effective weight of tie/ballast", Force, W;
    kz, "KZ spring group vertical stiffness", Stiffness, POS_K;
    keh, "KEH wheel/rail contact stiffness (tangent, at FREF)", Stiffness, POS_K;
    krr, "KRR rail/tie stiffness (tangent, at FREF)", Stiffness, POS_K;
    ktt, "KTT tie/ballast stiffness", Stiffness, POS_K;
    fsnub, "FSNUB spring group vertical snubbing", Force, Range::new(0.0, 1e8);
    ch, "CH wheel/rail damping", Damping, NONNEG_C;
    cr, "CR rail/tie damping (compression)", Damping, NONNEG_C;
    cr_extension_ratio, "rail/tie damping in extension / CR", Dimensionless, Range::new(0.0, 1.0);
    ct, "CT tie/ballast damping", Damping, NONNEG_C;
    lba, "LBA side frame lateral separation", Length, LEN;
    gauge, "G effective gauge", Length, LEN;
    rwhl, "RWHL wheel tread radius", Length, Range::new(0.05, 5.0);
    eirail, "EIRAIL EI of rail", FlexuralRigidity, Range::new(1.0, 1e12);
    ma, "MA wheelset effective mass", Mass, Range::new(1e-6, 1e6);
    fst, "FST static wheel vertical load", Force, Range::new(1.0, 1e8);
    fref, "FREF load at which KEH and KRR are given", Force, Range::new(1.0, 1e8);
}

impl Table42 {
    /// The derived rows from the primary ones (what Table 4-2 prints with *).
    pub fn derived(&self) -> Table42Derived {
        let k_h = self.hertz_constant();
        let k_r = self.rail_tie_constant();
        Table42Derived {
            delzr: 2.0 * self.fst.sqrt() / k_r,
            delzt: self.fst / self.ktt,
            delzh: crate::formulas::hertz::static_approach(self.fst, k_h),
            ktr: 1.0 / (1.0 / (k_r * self.fst.sqrt()) + 1.0 / self.ktt),
        }
    }

    /// The Hertz constant K_H of Table 4-1 row 7, N^(2/3)/m: KEH = K_H·FREF^(1/3).
    pub fn hertz_constant(&self) -> f64 {
        self.keh / self.fref.cbrt()
    }

    /// The rail/tie constant K_r of Table 4-1 row 11, N^(1/2)/m: KRR = K_r·FREF^(1/2).
    pub fn rail_tie_constant(&self) -> f64 {
        self.krr / self.fref.sqrt()
    }

    /// Looks up a Table 4-2 preset by name.
    pub fn preset(name: &str, field: &str) -> Result<Table42> {
        match name {
            "table4_2_joint" => Ok(table4_2_joint()),
            "table4_2_flat" => Ok(table4_2_flat()),
            "table4_2_flat_empty" => Ok(table4_2_flat_empty()),
            "table4_3_as_4dof" => Ok(table4_3_as_4dof()),
            _ => Err(Error::invalid(
                field,
                format!(
                    "unknown preset '{}'; use one of: {}",
                    name.chars().take(40).collect::<String>(),
                    TABLE42_PRESETS.join(", ")
                ),
            )),
        }
    }
}

/// Names of the 4-DOF presets.
pub const TABLE42_PRESETS: [&str; 4] = [
    "table4_2_joint",
    "table4_2_flat",
    "table4_2_flat_empty",
    "table4_3_as_4dof",
];

/// lb → N.
pub(crate) fn lb(x: f64) -> f64 {
    x * LBF
}
/// lb/in → N/m.
pub(crate) fn lb_in(x: f64) -> f64 {
    x * LB_PER_IN
}
/// lb·s/in → N·s/m.
pub(crate) fn lb_s_in(x: f64) -> f64 {
    x * LB_S_PER_IN
}
fn inch(x: f64) -> f64 {
    x * INCH
}

/// Table 4-2, "Rail Joint" column: loaded 100-ton hopper car (70-ton load) on
/// wood-tie track, Joint No. 50.
pub fn table4_2_joint() -> Table42 {
    Table42 {
        wcar: lb(0.1840e6),
        wtrf: lb(0.1700e4),
        wsf: lb(0.1500e4),
        waxle: lb(0.1710e4),
        whl: lb(0.7700e3),
        wrt: lb(0.1270e3),
        wtb: lb(0.6390e3),
        kz: lb_in(0.2500e5),
        keh: lb_in(0.8930e7),
        krr: lb_in(0.1650e7),
        ktt: lb_in(0.3260e6),
        fsnub: lb(0.2310e4),
        ch: lb_s_in(0.3430e3),
        cr: lb_s_in(0.8850e3),
        cr_extension_ratio: 0.2,
        ct: lb_s_in(0.4560e3),
        lba: inch(0.7900e2),
        gauge: inch(0.5950e2),
        rwhl: inch(0.1800e2),
        // printed units lb/in² are a slip for lb·in² (NOTES.md)
        eirail: 0.2490e10 * LBF * INCH * INCH,
        ma: 0.4767e1 * LB_S2_PER_IN,
        fst: lb(0.2580e5),
        fref: lb(0.2580e5),
    }
}

/// Table 4-2, "Flat Wheel" column: loaded 100-ton freight car, wood-tie track.
/// FSNUB is printed .2310E+6 (231 kip would lock the suspension): read as 2,310 lb,
/// the joint column's value (NOTES.md).
pub fn table4_2_flat() -> Table42 {
    Table42 {
        wcar: lb(0.2416e6),
        wtrf: lb(0.1700e4),
        wsf: lb(0.1500e4),
        waxle: lb(0.1710e4),
        whl: lb(0.7700e3),
        wrt: lb(0.1230e3),
        wtb: lb(0.5270e3),
        kz: lb_in(0.2500e5),
        keh: lb_in(0.9690e7),
        krr: lb_in(0.1800e7),
        ktt: lb_in(0.5890e6),
        fsnub: lb(0.2310e4),
        ch: lb_s_in(0.3520e3),
        cr: lb_s_in(0.9110e3),
        cr_extension_ratio: 0.2,
        ct: lb_s_in(0.5980e3),
        lba: inch(0.7900e2),
        gauge: inch(0.5950e2),
        rwhl: inch(0.1800e2),
        eirail: 0.2490e10 * LBF * INCH * INCH,
        ma: 0.5055e1 * LB_S2_PER_IN,
        fst: lb(0.3300e5),
        fref: lb(0.3300e5),
    }
}

/// Weight of the two trucks' unsprung and truck parts that WCAR excludes:
/// 2 × (WTRF + 2 WSF + 2 WAXLE + 4 WHL) = 22,400 lb. Both Table 4-2 columns satisfy
/// WCAR = 8·FST − 22,400 lb exactly (184,000 and 241,600 lb).
pub const TRUCKS_LB: f64 = 22_400.0;

/// Empty 100-ton freight car on the same wood-tie track (Section 4.3: "≈ 8,000 lb
/// static wheel load"; the report gives no other empty-car values). Assumptions:
/// FST = 8,000 lb; WCAR = 8·FST − 22,400 lb = 41,600 lb (the rule both printed
/// columns obey); everything else from the flat column, with the nonlinear contact
/// and rail/tie constants kept (FREF stays 33,000 lb, so the tangent stiffnesses at
/// 8,000 lb follow from the same wheel and track).
pub fn table4_2_flat_empty() -> Table42 {
    let mut t = table4_2_flat();
    t.fst = lb(8_000.0);
    t.wcar = lb(8.0 * 8_000.0 - TRUCKS_LB);
    t
}

/// The Table 4-3 Amcoach on concrete ties mapped onto the 4-DOF model, for the report's
/// comparison ("the simple BOEF model tended to overestimate the peak impact loads"):
/// WCAR as printed with four secondary spring groups (KZ = KZ2/2 per side, no
/// snubbing), MA, KEH = KH·FST^(1/3) and KRR at FST = 16,000 lb, WTB = WTIE + WB,
/// KTT = KTT and KB in series (so the track is the measured 650,000 lb/in), CT = CTT and
/// CB in series, CR = CRE with symmetric damping, CH = CHM.
pub fn table4_3_as_4dof() -> Table42 {
    let series = |a: f64, b: f64| a * b / (a + b);
    let fst = lb(16_000.0);
    Table42 {
        wcar: lb(0.1005e6),
        wtrf: lb(0.3050e4),
        wsf: lb(0.1890e4),
        waxle: lb(0.2050e4),
        whl: lb(0.7100e3),
        wrt: lb(0.7950e2),
        wtb: lb(0.5510e3 + 0.1913e4),
        kz: lb_in(0.5 * 0.3700e4),
        keh: 0.3022e6 * LB_PER_IN / LBF.cbrt() * fst.cbrt(),
        krr: lb_in(0.7853e7),
        ktt: lb_in(series(0.2040e7, 0.1087e7)),
        fsnub: 0.0,
        ch: lb_s_in(0.2510e3),
        cr: lb_s_in(0.5050e3),
        cr_extension_ratio: 1.0,
        ct: lb_s_in(series(0.6830e3, 0.1393e4)),
        lba: inch(46.0),
        gauge: inch(59.5),
        rwhl: inch(18.0),
        eirail: 0.2490e10 * LBF * INCH * INCH,
        ma: 0.3731e1 * LB_S2_PER_IN,
        fst,
        fref: fst,
    }
}

/// Table 4-2 derived rows as printed, both columns: (DELZR in, DELZT in, DELZH in,
/// KTR lb/in), for validation against [`Table42::derived`].
pub const TABLE42_PRINTED_DERIVED: [(f64, f64, f64, f64); 2] = [
    (0.3127e-1, 0.7914e-1, 0.4335e-2, 0.2722e6),
    (0.3667e-1, 0.5603e-1, 0.5108e-2, 0.4438e6),
];

/// Joint No. 50 geometry (Table 4-2 joint column: DELSM, DELCSP, RJ, BETAT, BETAR).
pub fn joint50() -> crate::formulas::joint::JointGeometry {
    crate::formulas::joint::JointGeometry {
        long_dip_m: inch(0.400),
        batter_m: inch(0.1000),
        beta_t_per_m: 0.0208 / INCH,
        beta_r_per_m: 0.1080 / INCH,
        stiffness_ratio: 0.75,
    }
}

/// The battered engine burn of Section 5.2 (Fig 5-5): 0.090 in deep over about 60 in,
/// read as Eqs 29-33's joint-like shape (the text: older burns "showed long-wavelength
/// dips on the order of 60 in. that resembled dipped rail joints") — a 60 in cusped dip
/// of 0.075 in plus the burn itself, 0.015 in over 6.5 in ("the wheel drops 0.015 to
/// 0.018 in. in a span of 6 to 7 in.", Section 5.1), centred together, no stiffness
/// change (R_j = 1).
pub fn engine_burn() -> crate::formulas::joint::JointGeometry {
    crate::formulas::joint::JointGeometry {
        long_dip_m: inch(0.075),
        batter_m: inch(0.015),
        beta_t_per_m: 5.0 / inch(60.0),
        beta_r_per_m: 5.0 / inch(6.5),
        stiffness_ratio: 1.0,
    }
}

/// Table 3-1 (CWR test section), with a normal-body standard deviation of
/// `cov` × the class mean (the report gives none; ≈ 0.16 fits Table 3-3, NOTES.md).
pub fn table3_1(cov: f64) -> Vec<VehicleClass> {
    let rows: [(&str, f64, f64, f64, f64); 5] = [
        ("Locomotives", 8.8, 33.5, 5.5, 0.045),
        ("Cars > 110T GWT", 17.7, 32.9, 7.4, 0.045),
        ("Cars 70T - 110T", 14.3, 22.3, 5.9, 0.058),
        ("Cars 40T - 70T", 29.6, 14.1, 4.0, 0.019),
        ("Cars < 40T", 29.6, 8.4, 4.0, 0.110),
    ];
    rows.iter()
        .map(|&(name, pct, mean, dyn_, r)| VehicleClass {
            name: name.into(),
            share: pct / 100.0,
            mean_n: mean * KIP,
            sigma_n: cov * mean * KIP,
            mean_dyn_n: dyn_ * KIP,
            r,
        })
        .collect()
}

/// Table 3-3 as printed: (level exceeded as a fraction, predicted vertical load kip).
pub const TABLE3_3_LOADS: [(f64, f64); 8] = [
    (0.5, 15.6),
    (0.1, 34.8),
    (0.01, 42.5),
    (1e-3, 49.4),
    (1e-4, 63.7),
    (1e-5, 80.0),
    (1e-6, 96.0),
    (1e-7, 112.0),
];

/// Table 3-3 as printed: MGT columns.
pub const TABLE3_3_MGT: [f64; 3] = [25.0, 50.0, 75.0];

/// Table 3-3 as printed: days between exceedances (rows 0.1 % … 1e-5 %; columns 25,
/// 50, 75 MGT).
pub const TABLE3_3_DAYS: [(f64, [f64; 3]); 5] = [
    (1e-3, [0.27, 0.13, 0.09]),
    (1e-4, [2.7, 1.3, 0.9]),
    (1e-5, [27.0, 13.0, 9.0]),
    (1e-6, [270.0, 130.0, 90.0]),
    (1e-7, [2700.0, 1300.0, 900.0]),
];

/// Table 4-3: Amcoach passenger car on Northeast Corridor concrete-tie track (7-DOF
/// model), as printed (US units). Garbled OCR cells are marked and reconstructed in
/// docs/MODEL.md.
pub const TABLE4_3_US: &[(&str, f64, &str)] = &[
    ("wcar", 0.1005e6, "lb"),
    ("wtrf", 0.3050e4, "lb"),
    ("wsf", 0.1890e4, "lb"),
    ("waxle", 0.2050e4, "lb"),
    ("whl", 0.7100e3, "lb"),
    ("wrt", 0.7950e2, "lb"),
    ("wtie", 0.5510e3, "lb"),
    ("wb", 0.1913e4, "lb"),
    ("ma", 0.3731e1, "lb·s²/in"),
    ("pjsf", 0.4245e4, "lb·in·s²"),
    ("rja", 0.5254e4, "lb·in·s²"),
    ("kz1", 0.5000e6, "lb/in"),
    ("kz2", 0.3700e4, "lb/in"),
    ("kbrg", 0.1613e6, "lb/in"),
    ("kthe", 0.5000e7, "lb·in/rad"),
    ("kh", 0.3022e6, "lb/in per lb^(1/3)"),
    ("krr", 0.7853e7, "lb/in"),
    ("ktt", 0.2040e7, "lb/in"),
    ("kb", 0.1087e7, "lb/in"),
    ("cz1", 0.1500e3, "lb·s/in"),
    ("cz2", 0.2400e3, "lb·s/in"),
    ("cbrg", 0.1250e3, "lb·s/in"),
    ("cthe", 0.1000e6, "lb·in·s/rad"),
    ("chm", 0.2510e3, "lb·s/in"),
    ("cre", 0.5050e3, "lb·s/in"),
    ("ctt", 0.6830e3, "lb·s/in"),
    ("cb", 0.1393e4, "lb·s/in"),
    ("la", 102.0, "in"),
    ("lba", 46.0, "in"),
    ("g", 59.5, "in"),
    ("rwhl", 18.0, "in"),
    ("eirail", 0.2490e10, "lb·in²"),
    ("ftrup", 0.4000e4, "lb"),
    ("omega1", 679.0, "rad/s"),
    ("zeta1", 0.02, ""),
    ("phild1", 0.147, ""),
    ("omega2", 2098.0, "rad/s"),
    ("phild2", 0.8491, ""),
    ("omega3", 3977.0, "rad/s"),
    ("omega4", 6490.0, "rad/s"),
];

/// Section 4.4 / 5: Northeast Corridor track figures (tangent stiffness, modulus).
pub const NEC_TRACK_STIFFNESS_LB_IN: f64 = 650_000.0;
/// Track modulus per rail, lb/in/in.
pub const NEC_TRACK_MODULUS_LB_IN_IN: f64 = 10_400.0;

/// Jenkins' C2 of Eq 6 (lb/in per lb^(1/2)) for "average" track, Section 2.1.
pub const EQ6_C2_US: f64 = 2760.0;
