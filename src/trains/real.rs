//! Real high-speed trains, and the high-speed trains of EN 1991-2 Annex D, whose axles can be
//! taken from a published source, as data: each train's axles (offset behind the first axle, m;
//! static axle load, kN), its source, and the regular lengths that drive its resonances. Pure
//! data and its conversion to a [`LoadTrain`]: no files, no printing.
//!
//! The lists are carried over from public repositories as numbers only (axle tables, or the car
//! geometry and masses of a vehicle model), each named with its repository, path and commit in
//! [`RealTrain::source`]:
//!
//! - `ave`: the AVE (TGV-type articulated train, two coupled units of 200.15 m), CALDINTAV
//!   (Universidad Politécnica de Madrid), `caldintav/trains/ave.def`;
//! - `ice-2` and `talgo-350`: the ICE 2 and the Talgo 350 of the Spanish railway bridge actions
//!   instruction IAPF (2007), Annex C, clause C.2, as transcribed in the `xcfem/xc` structural
//!   library, `python_modules/actions/railway_traffic/IAPF_rail_load_models.py`;
//! - `ice-3` and `shinkansen-300`: the vehicle models of NTNU's train-track-bridge tool TTB-2D
//!   (`DanielCanteroNTNU/TTB-2D`, `TrainProp_*.m`), which give each car's body, bogie and
//!   wheelset masses and its bogie and axle spacings; the axle list is the cars' geometry as
//!   TTB-2D strings them together (`B43_ModelGeometry.m`: bogie centres `Le` apart across a
//!   coupling) and each axle's load the static weight the model puts on it (body weight split
//!   between the bogies by its centre of gravity, half a bogie and one wheelset per axle,
//!   g = 9.81 m/s² as in TTB-2D's `B07_OptionsProcessing.m`);
//! - `en-fatigue-type-3` and `en-fatigue-type-4`: the two high-speed passenger trains of
//!   EN 1991-2:2003 Annex D (traffic for fatigue, types 3 and 4), as transcribed in KTH's
//!   BeamStat_rail (`addeKTH/BeamStat_rail`, `trains.js`); they are the code's models of the
//!   ICE-type and TGV-type trains, not measured trains.
//!
//! The regular lengths are the repeated distances of each composition (bogie centres of
//! consecutive trailers, coach lengths, or the single axles between Talgo coaches);
//! `tests/validation/trains_real.rs` checks each against the distances found in the axle list
//! itself.

use crate::dynamics::{LoadTrain, PointForce};

/// One real train of the library.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RealTrain {
    /// The name to use in a design file, lower case ("ice-2").
    pub id: &'static str,
    /// Display title ("ICE 2").
    pub title: &'static str,
    /// Where the axle list is published: document, repository, path and commit.
    pub source: &'static str,
    /// (offset behind the first axle, m; static axle load, kN), ascending offsets.
    pub axles: &'static [(f64, f64)],
    /// Named regular lengths, m, for resonance speeds v = f_n d / j.
    pub regular_lengths: &'static [(&'static str, f64)],
}

impl RealTrain {
    /// The train as moving point forces (N at offsets in m, offset 0 at the first axle).
    pub fn train(&self) -> LoadTrain {
        LoadTrain {
            name: self.title.to_string(),
            forces: self
                .axles
                .iter()
                .map(|&(offset, kn)| PointForce {
                    offset,
                    force: kn * 1e3,
                })
                .collect(),
            patches: vec![],
        }
    }

    /// The regular lengths, m, in the form [`super::LibraryTrain`] carries them.
    pub fn characteristic_lengths(&self) -> Vec<(String, f64)> {
        self.regular_lengths
            .iter()
            .map(|&(name, d)| (name.to_string(), d))
            .collect()
    }

    /// Sum of the axle loads, kN.
    pub fn total_kn(&self) -> f64 {
        self.axles.iter().map(|a| a.1).sum()
    }

    /// First to last axle, m.
    pub fn length(&self) -> f64 {
        self.axles.last().map_or(0.0, |a| a.0)
    }
}

/// Every real train of the library, in listing order.
pub const REAL_TRAINS: [RealTrain; 7] = [
    AVE,
    ICE_2,
    TALGO_350,
    ICE_3,
    SHINKANSEN_300,
    EN_FATIGUE_TYPE_3,
    EN_FATIGUE_TYPE_4,
];

/// The real train with library id `id` (already normalised to lower case), or `None`.
pub fn real_train(id: &str) -> Option<RealTrain> {
    REAL_TRAINS.iter().copied().find(|t| t.id == id)
}

const CALDINTAV_AVE: &str = "CALDINTAV (Universidad Politécnica de Madrid), repository \
    khanh-nguyen-gia/caldintav, file caldintav/trains/ave.def, commit \
    06ff19d4e852d1f1e3b36d98ab12fa22a0f6363e";

const IAPF_XC: &str = "IAPF (Instrucción de acciones a considerar en puentes de ferrocarril, \
    2007), Annex C, clause C.2, as transcribed in repository xcfem/xc, file \
    python_modules/actions/railway_traffic/IAPF_rail_load_models.py, commit \
    02e597dddc9b7fecd3c01f9541c04dc17ba1762b";

/// AVE, two coupled units: per unit a power car, eight articulated trailers on nine shared
/// bogies 18.7 m apart, and a power car; 52 axles, 8429.2 kN, 393.31 m.
pub const AVE: RealTrain = RealTrain {
    id: "ave",
    title: "AVE",
    source: CALDINTAV_AVE,
    axles: &[
        (0.0, 172.1),
        (3.0, 172.1),
        (14.0, 170.7),
        (17.0, 170.7),
        (20.28, 131.6),
        (23.28, 131.6),
        (38.98, 161.9),
        (41.98, 161.9),
        (57.68, 169.2),
        (60.68, 169.2),
        (76.38, 167.9),
        (79.38, 167.9),
        (95.08, 160.5),
        (98.08, 160.5),
        (113.78, 167.9),
        (116.78, 167.9),
        (132.48, 169.2),
        (135.48, 169.2),
        (151.18, 161.9),
        (154.18, 161.9),
        (169.88, 131.6),
        (172.88, 131.6),
        (176.16, 170.7),
        (179.16, 170.7),
        (190.16, 172.1),
        (193.16, 172.1),
        (200.15, 172.1),
        (203.15, 172.1),
        (214.15, 170.7),
        (217.15, 170.7),
        (220.43, 131.6),
        (223.43, 131.6),
        (239.13, 161.9),
        (242.13, 161.9),
        (257.83, 169.2),
        (260.83, 169.2),
        (276.53, 167.9),
        (279.53, 167.9),
        (295.23, 160.5),
        (298.23, 160.5),
        (313.93, 167.9),
        (316.93, 167.9),
        (332.63, 169.2),
        (335.63, 169.2),
        (351.33, 161.9),
        (354.33, 161.9),
        (370.03, 131.6),
        (373.03, 131.6),
        (376.31, 170.7),
        (379.31, 170.7),
        (390.31, 172.1),
        (393.31, 172.1),
    ],
    regular_lengths: &[("trailer bogie spacing", 18.7)],
};

/// ICE 2: a power car, twelve trailers of 26.4 m with bogies 19 m apart, a power car; 56 axles,
/// 6936 kN, 350.52 m.
pub const ICE_2: RealTrain = RealTrain {
    id: "ice-2",
    title: "ICE 2",
    source: IAPF_XC,
    axles: &[
        (0.00, 195.0),
        (3.00, 195.0),
        (11.46, 195.0),
        (14.46, 195.0),
        (19.31, 112.0),
        (21.81, 112.0),
        (38.31, 112.0),
        (40.81, 112.0),
        (45.71, 112.0),
        (48.21, 112.0),
        (64.71, 112.0),
        (67.21, 112.0),
        (72.11, 112.0),
        (74.61, 112.0),
        (91.11, 112.0),
        (93.61, 112.0),
        (98.51, 112.0),
        (101.01, 112.0),
        (117.51, 112.0),
        (120.01, 112.0),
        (124.91, 112.0),
        (127.41, 112.0),
        (143.91, 112.0),
        (146.41, 112.0),
        (151.31, 112.0),
        (153.81, 112.0),
        (170.31, 112.0),
        (172.81, 112.0),
        (177.71, 112.0),
        (180.21, 112.0),
        (196.71, 112.0),
        (199.21, 112.0),
        (204.11, 112.0),
        (206.61, 112.0),
        (223.11, 112.0),
        (225.61, 112.0),
        (230.51, 112.0),
        (233.01, 112.0),
        (249.51, 112.0),
        (252.01, 112.0),
        (256.91, 112.0),
        (259.41, 112.0),
        (275.91, 112.0),
        (278.41, 112.0),
        (283.31, 112.0),
        (285.81, 112.0),
        (302.31, 112.0),
        (304.81, 112.0),
        (309.71, 112.0),
        (312.21, 112.0),
        (328.71, 112.0),
        (331.21, 112.0),
        (336.06, 195.0),
        (339.06, 195.0),
        (347.52, 195.0),
        (350.52, 195.0),
    ],
    regular_lengths: &[("coach length", 26.4)],
};

/// Talgo 350, two coupled units: per unit a power car, coaches on single axles 13.14 m apart,
/// a power car; 40 axles of 170 kN, 6800 kN, 356.05 m.
pub const TALGO_350: RealTrain = RealTrain {
    id: "talgo-350",
    title: "Talgo 350",
    source: IAPF_XC,
    axles: &[
        (0.00, 170.0),
        (2.65, 170.0),
        (11.00, 170.0),
        (13.65, 170.0),
        (19.13, 170.0),
        (28.10, 170.0),
        (41.24, 170.0),
        (54.38, 170.0),
        (67.52, 170.0),
        (80.66, 170.0),
        (93.80, 170.0),
        (106.94, 170.0),
        (120.08, 170.0),
        (133.22, 170.0),
        (146.36, 170.0),
        (155.33, 170.0),
        (160.80, 170.0),
        (163.45, 170.0),
        (171.80, 170.0),
        (174.45, 170.0),
        (181.60, 170.0),
        (184.25, 170.0),
        (192.60, 170.0),
        (195.25, 170.0),
        (200.73, 170.0),
        (209.70, 170.0),
        (222.84, 170.0),
        (235.98, 170.0),
        (249.12, 170.0),
        (262.26, 170.0),
        (275.40, 170.0),
        (288.54, 170.0),
        (301.68, 170.0),
        (314.82, 170.0),
        (327.96, 170.0),
        (336.93, 170.0),
        (342.40, 170.0),
        (345.05, 170.0),
        (353.40, 170.0),
        (356.05, 170.0),
    ],
    regular_lengths: &[("coach length", 13.14)],
};

const TTB_ICE_3: &str = "Goicolea (2014), Simplified mechanical description of AVE S-103 - ICE3 \
    Velaro E high speed train (Universidad Politécnica de Madrid), as given in TTB-2D (D. Cantero, \
    NTNU), repository DanielCanteroNTNU/TTB-2D, files TrainProp_AVE_S103_ICE3_Velaro_E_C1.m, \
    _C2367.m, _C45.m, _C8.m and the 8-car composition of A01_Train.m, commit \
    ebb0721dd9a7f4473d167b3f3d847b787aea79f1; axle loads are the static weight of the vehicle \
    model's masses, g = 9.81 m/s^2";

const TTB_SHINKANSEN_300: &str = "Wu and Yang (2003), Engineering Structures 25(2), 251-265, as \
    given in TTB-2D (D. Cantero, NTNU), repository DanielCanteroNTNU/TTB-2D, file \
    TrainProp_ShinkansenS300.m, commit ebb0721dd9a7f4473d167b3f3d847b787aea79f1 (one car); 16 \
    such cars, the series 300's 16-car formation, strung as TTB-2D strings cars; axle loads are \
    the static weight of the vehicle model's masses, g = 9.81 m/s^2";

const EN_ANNEX_D_BEAMSTAT: &str = "EN 1991-2:2003 Annex D (traffic for fatigue), as transcribed in \
    BeamStat_rail (KTH), repository addeKTH/BeamStat_rail, file trains.js, commit \
    8b19cdacd0fb1ff5604726cad2396a9d5e1d74cd";

const EN_ANNEX_D_TYPE_3: &str = "EN 1991-2:2003 Annex D (traffic for fatigue), as transcribed in \
    BeamStat_rail (KTH), repository addeKTH/BeamStat_rail, file trains.js, commit \
    8b19cdacd0fb1ff5604726cad2396a9d5e1d74cd, with each coach read as 2.45 m end, 2.5 m \
    wheelbase, 16.5 m, 2.5 m wheelbase, 2.45 m end, where BeamStat_rail has the 2.5 m and 2.45 m \
    the other way round (see docs/method.md)";

/// ICE 3 / Velaro E (AVE S103), eight cars: end cars of 25.835 m and six middle cars of
/// 24.775 m over the couplings, bogies 17.375 m apart with a 2.5 m wheelbase, 7.4 m between
/// bogie centres across a coupling. Cars 4 and 5 are lighter (55.4 t against 62 t in the
/// model): axles of 135.8685 kN under them, 152.055 kN under the others. 32 axles, 4736.268 kN,
/// 193.3 m first to last axle (200.32 m over the car ends).
pub const ICE_3: RealTrain = RealTrain {
    id: "ice-3",
    title: "ICE 3 / Velaro E (AVE S103)",
    source: TTB_ICE_3,
    axles: &[
        (0.000, 152.055),
        (2.500, 152.055),
        (17.375, 152.055),
        (19.875, 152.055),
        (24.775, 152.055),
        (27.275, 152.055),
        (42.150, 152.055),
        (44.650, 152.055),
        (49.550, 152.055),
        (52.050, 152.055),
        (66.925, 152.055),
        (69.425, 152.055),
        (74.325, 135.8685),
        (76.825, 135.8685),
        (91.700, 135.8685),
        (94.200, 135.8685),
        (99.100, 135.8685),
        (101.600, 135.8685),
        (116.475, 135.8685),
        (118.975, 135.8685),
        (123.875, 152.055),
        (126.375, 152.055),
        (141.250, 152.055),
        (143.750, 152.055),
        (148.650, 152.055),
        (151.150, 152.055),
        (166.025, 152.055),
        (168.525, 152.055),
        (173.425, 152.055),
        (175.925, 152.055),
        (190.800, 152.055),
        (193.300, 152.055),
    ],
    regular_lengths: &[("coach length", 24.775)],
};

/// Shinkansen series 300, sixteen equal cars of 25 m (bogies 17.5 m apart, 2.5 m wheelbase,
/// 7.5 m between bogie centres across a coupling), each of 54.95 t in the model: 64 axles of
/// 134.764875 kN, 8624.952 kN, 395 m first to last axle. The source models one car; the
/// sixteen-car train is guideway's composition of it.
pub const SHINKANSEN_300: RealTrain = RealTrain {
    id: "shinkansen-300",
    title: "Shinkansen series 300 (16 cars)",
    source: TTB_SHINKANSEN_300,
    axles: &[
        (0.000, 134.764875),
        (2.500, 134.764875),
        (17.500, 134.764875),
        (20.000, 134.764875),
        (25.000, 134.764875),
        (27.500, 134.764875),
        (42.500, 134.764875),
        (45.000, 134.764875),
        (50.000, 134.764875),
        (52.500, 134.764875),
        (67.500, 134.764875),
        (70.000, 134.764875),
        (75.000, 134.764875),
        (77.500, 134.764875),
        (92.500, 134.764875),
        (95.000, 134.764875),
        (100.000, 134.764875),
        (102.500, 134.764875),
        (117.500, 134.764875),
        (120.000, 134.764875),
        (125.000, 134.764875),
        (127.500, 134.764875),
        (142.500, 134.764875),
        (145.000, 134.764875),
        (150.000, 134.764875),
        (152.500, 134.764875),
        (167.500, 134.764875),
        (170.000, 134.764875),
        (175.000, 134.764875),
        (177.500, 134.764875),
        (192.500, 134.764875),
        (195.000, 134.764875),
        (200.000, 134.764875),
        (202.500, 134.764875),
        (217.500, 134.764875),
        (220.000, 134.764875),
        (225.000, 134.764875),
        (227.500, 134.764875),
        (242.500, 134.764875),
        (245.000, 134.764875),
        (250.000, 134.764875),
        (252.500, 134.764875),
        (267.500, 134.764875),
        (270.000, 134.764875),
        (275.000, 134.764875),
        (277.500, 134.764875),
        (292.500, 134.764875),
        (295.000, 134.764875),
        (300.000, 134.764875),
        (302.500, 134.764875),
        (317.500, 134.764875),
        (320.000, 134.764875),
        (325.000, 134.764875),
        (327.500, 134.764875),
        (342.500, 134.764875),
        (345.000, 134.764875),
        (350.000, 134.764875),
        (352.500, 134.764875),
        (367.500, 134.764875),
        (370.000, 134.764875),
        (375.000, 134.764875),
        (377.500, 134.764875),
        (392.500, 134.764875),
        (395.000, 134.764875),
    ],
    regular_lengths: &[("car length", 25.0)],
};

/// EN 1991-2 Annex D type 3, high-speed passenger train: a power car of 21.16 m (four axles of
/// 200 kN: 4.7 m, then 3 + 8.46 + 3 m, then 2.0 m to its end), thirteen coaches of 26.4 m (four
/// axles of 150 kN: 2.45 m from the coach end, bogies of 2.5 m wheelbase 19 m apart), a power car
/// mirrored; 60 axles, 9400 kN, 376.12 m first to last axle (385.52 m over the ends).
///
/// The coach's dimension chain 2.45 / 2.5 / 16.5 / 2.5 / 2.45 m (coach end, wheelbase, between
/// bogies, wheelbase, coach end) is read in this order; BeamStat_rail writes it as 2.5 / 2.45 /
/// 16.5 / 2.45 / 2.5 m (a 2.45 m wheelbase, 2.5 m ends). Both give the 26.4 m coach and 19 m
/// bogie centres; they differ by 0.05 m in each axle of a coach. The order here is that of a
/// second public transcription of Annex D and of the ICE 2 list of IAPF (`ice-2`: 2.5 m
/// wheelbase, 4.9 m between the axles either side of a coupling), whose 26.4 m coaches type 3
/// stands for.
pub const EN_FATIGUE_TYPE_3: RealTrain = RealTrain {
    id: "en-fatigue-type-3",
    title: "EN 1991-2 Annex D type 3 (high-speed passenger train)",
    source: EN_ANNEX_D_TYPE_3,
    axles: &[
        (0.000, 200.0),
        (3.000, 200.0),
        (11.460, 200.0),
        (14.460, 200.0),
        (18.910, 150.0),
        (21.410, 150.0),
        (37.910, 150.0),
        (40.410, 150.0),
        (45.310, 150.0),
        (47.810, 150.0),
        (64.310, 150.0),
        (66.810, 150.0),
        (71.710, 150.0),
        (74.210, 150.0),
        (90.710, 150.0),
        (93.210, 150.0),
        (98.110, 150.0),
        (100.610, 150.0),
        (117.110, 150.0),
        (119.610, 150.0),
        (124.510, 150.0),
        (127.010, 150.0),
        (143.510, 150.0),
        (146.010, 150.0),
        (150.910, 150.0),
        (153.410, 150.0),
        (169.910, 150.0),
        (172.410, 150.0),
        (177.310, 150.0),
        (179.810, 150.0),
        (196.310, 150.0),
        (198.810, 150.0),
        (203.710, 150.0),
        (206.210, 150.0),
        (222.710, 150.0),
        (225.210, 150.0),
        (230.110, 150.0),
        (232.610, 150.0),
        (249.110, 150.0),
        (251.610, 150.0),
        (256.510, 150.0),
        (259.010, 150.0),
        (275.510, 150.0),
        (278.010, 150.0),
        (282.910, 150.0),
        (285.410, 150.0),
        (301.910, 150.0),
        (304.410, 150.0),
        (309.310, 150.0),
        (311.810, 150.0),
        (328.310, 150.0),
        (330.810, 150.0),
        (335.710, 150.0),
        (338.210, 150.0),
        (354.710, 150.0),
        (357.210, 150.0),
        (361.660, 200.0),
        (364.660, 200.0),
        (373.120, 200.0),
        (376.120, 200.0),
    ],
    regular_lengths: &[("coach length", 26.4)],
};

/// EN 1991-2 Annex D type 4, high-speed passenger train (articulated): a power car of 22.15 m
/// (four axles of 170 kN: 3.5 m, then 3 + 11 + 3 m, then 1.65 m to its end), an end trailer of
/// 21.85 m on its own bogie and the first shared one, eight trailers of 18.7 m between shared
/// bogies of 3 m wheelbase, an end trailer and a power car mirrored; every axle 170 kN; 30 axles,
/// 5100 kN, 230.6 m first to last axle (237.6 m over the ends).
pub const EN_FATIGUE_TYPE_4: RealTrain = RealTrain {
    id: "en-fatigue-type-4",
    title: "EN 1991-2 Annex D type 4 (high-speed passenger train, articulated)",
    source: EN_ANNEX_D_BEAMSTAT,
    axles: &[
        (0.000, 170.0),
        (3.000, 170.0),
        (14.000, 170.0),
        (17.000, 170.0),
        (20.300, 170.0),
        (23.300, 170.0),
        (39.000, 170.0),
        (42.000, 170.0),
        (57.700, 170.0),
        (60.700, 170.0),
        (76.400, 170.0),
        (79.400, 170.0),
        (95.100, 170.0),
        (98.100, 170.0),
        (113.800, 170.0),
        (116.800, 170.0),
        (132.500, 170.0),
        (135.500, 170.0),
        (151.200, 170.0),
        (154.200, 170.0),
        (169.900, 170.0),
        (172.900, 170.0),
        (188.600, 170.0),
        (191.600, 170.0),
        (207.300, 170.0),
        (210.300, 170.0),
        (213.600, 170.0),
        (216.600, 170.0),
        (227.600, 170.0),
        (230.600, 170.0),
    ],
    regular_lengths: &[("trailer bogie spacing", 18.7)],
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_are_ascending_from_zero_with_positive_loads() {
        for t in REAL_TRAINS {
            assert_eq!(t.axles[0].0, 0.0, "{}", t.id);
            assert!(t.axles.windows(2).all(|w| w[1].0 > w[0].0), "{}", t.id);
            assert!(t.axles.iter().all(|a| a.1 > 0.0), "{}", t.id);
            assert_eq!(t.train().forces.len(), t.axles.len());
        }
        assert!(real_train("ice-2").is_some());
        assert!(real_train("ice-3").is_some());
        assert!(real_train("thalys").is_none());
    }
}
