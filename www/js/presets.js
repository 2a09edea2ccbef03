// Starting points: the report cases of examples/*.json (generated from them; keep in
// step), as scenario documents. Presets are only starting points: every value can be
// overridden on the page.
(function (RI) {
  "use strict";
  RI.presets = {
 "engine_burn_120mph_7dof": {
  "version": 1,
  "kind": "impact",
  "title": "Battered engine burn, Amcoach on Northeast Corridor concrete ties, 120 mph, 7-DOF (Section 5.2: 66 kip, impact factor 4.1)",
  "units": "us",
  "inputs": {
   "model": "7dof",
   "speed": "120 mph",
   "vehicle_track": {
    "preset": "table4_3_amcoach"
   },
   "excitations": [
    {
     "type": "joint",
     "preset": "engine_burn"
    }
   ]
  }
 },
 "joint50_65mph": {
  "version": 1,
  "kind": "impact",
  "title": "Joint No. 50, loaded hopper car, 65 mph (Section 4.2, Fig 4-6: P1 70 kip, P2 48 kip, tie plate 56 kip)",
  "units": "us",
  "inputs": {
   "speed": "65 mph",
   "vehicle_track": {
    "preset": "table4_2_joint"
   },
   "excitations": [
    {
     "type": "joint",
     "preset": "joint50"
    }
   ],
   "p2_lowpass": "200 Hz"
  }
 },
 "jenkins_nominal_joint": {
  "version": 1,
  "kind": "jenkins",
  "title": "Nominal dipped joint, Eqs 1 and 5 (Section 4.2: P1 = 58 kip, P2 = 38 kip)",
  "units": "us",
  "inputs": {
   "preset": "nominal_joint",
   "static_wheel_load": "25.8 kip",
   "speed": "65 mph",
   "dip_depth": "0.4 in",
   "dip_length": "240.38 in",
   "angle_convention": "cusped_span",
   "unsprung_mass": "4.767 lb*s^2/in",
   "track_damping": "456 lb*s/in"
  }
 },
 "flat_loaded_40mph": {
  "version": 1,
  "kind": "impact",
  "title": "2 in rounded flat, loaded 100-ton car, 40 mph",
  "units": "us",
  "inputs": {
   "speed": "40 mph",
   "vehicle_track": {
    "preset": "table4_2_flat"
   },
   "excitations": [
    {
     "type": "flat",
     "shape": "rounded",
     "length": "2 in"
    }
   ]
  }
 },
 "flat_1in_empty_55mph": {
  "version": 1,
  "kind": "impact",
  "title": "1 in rounded flat, empty 100-ton car, 55 mph (Section 4.3, Fig 4-9: about 30 kip, about 1 ms)",
  "units": "us",
  "inputs": {
   "speed": "55 mph",
   "vehicle_track": {
    "preset": "table4_2_flat_empty"
   },
   "excitations": [
    {
     "type": "flat",
     "shape": "rounded",
     "length": "1 in"
    }
   ]
  }
 },
 "flat_sweep": {
  "version": 1,
  "kind": "flat_sweep",
  "title": "Loaded 100-ton car, rounded flats 0.5-4 in x 5-100 mph (Fig 4-11)",
  "units": "us",
  "inputs": {
   "vehicle_track": {
    "preset": "table4_2_flat"
   },
   "shape": "rounded",
   "length_min": "0.5 in",
   "length_max": "4 in",
   "length_count": 15,
   "speed_min": "5 mph",
   "speed_max": "100 mph",
   "speed_count": 20
  }
 },
 "liftoff_loaded": {
  "version": 1,
  "kind": "liftoff",
  "title": "Zero-load speeds, loaded car",
  "units": "us",
  "inputs": {
   "vehicle_track": {
    "preset": "table4_2_flat"
   },
   "shape": "rounded",
   "lengths": [
    "1 in",
    "2 in",
    "3 in"
   ],
   "speed_min": "2 mph",
   "speed_max": "120 mph"
  }
 },
 "liftoff_empty": {
  "version": 1,
  "kind": "liftoff",
  "title": "Zero-load speeds, empty car (Section 4.3 table: 1 in 45 mph, 2 in 29 mph, 3 in 18 mph)",
  "units": "us",
  "inputs": {
   "vehicle_track": {
    "preset": "table4_2_flat_empty"
   },
   "shape": "rounded",
   "lengths": [
    "1 in",
    "2 in",
    "3 in"
   ],
   "speed_min": "2 mph",
   "speed_max": "120 mph"
  }
 },
 "profile_wheel_spline": {
  "version": 1,
  "kind": "impact",
  "title": "Measured wheel profile: 0.035 in x 7 in divot, loaded car, 60 mph (spline)",
  "units": "us",
  "inputs": {
   "speed": "60 mph",
   "vehicle_track": {
    "preset": "table4_2_flat"
   },
   "excitations": [
    {
     "type": "profile",
     "source": "wheel",
     "interpolation": "spline",
     "x_unit": "in",
     "y_unit": "in",
     "circumference": "113.1 in",
     "csv": "distance_in,deviation_in\n0,0\n0.9425,0\n1.885,0\n2.8275,0\n3.77,0\n4.7125,0\n5.655,0\n6.5975,0\n7.54,0\n8.4825,0\n9.425,0\n10.3675,0\n11.31,0\n12.2525,0\n13.195,0\n14.1375,0\n15.08,0\n16.0225,0\n16.965,0\n17.9075,0\n18.85,0\n19.7925,0\n20.735,0\n21.6775,0\n22.62,0\n23.5625,0\n24.505,0\n25.4475,0\n26.39,0\n27.3325,-0.004663\n28.275,-0.017893\n29.2175,-0.030858\n30.16,-0.03482\n31.1025,-0.027108\n32.045,-0.01292\n32.9875,-0.001819\n33.93,0\n34.8725,0\n35.815,0\n36.7575,0\n37.7,0\n38.6425,0\n39.585,0\n40.5275,0\n41.47,0\n42.4125,0\n43.355,0\n44.2975,0\n45.24,0\n46.1825,0\n47.125,0\n48.0675,0\n49.01,0\n49.9525,0\n50.895,0\n51.8375,0\n52.78,0\n53.7225,0\n54.665,0\n55.6075,0\n56.55,0\n57.4925,0\n58.435,0\n59.3775,0\n60.32,0\n61.2625,0\n62.205,0\n63.1475,0\n64.09,0\n65.0325,0\n65.975,0\n66.9175,0\n67.86,0\n68.8025,0\n69.745,0\n70.6875,0\n71.63,0\n72.5725,0\n73.515,0\n74.4575,0\n75.4,0\n76.3425,0\n77.285,0\n78.2275,0\n79.17,0\n80.1125,0\n81.055,0\n81.9975,0\n82.94,0\n83.8825,0\n84.825,0\n85.7675,0\n86.71,0\n87.6525,0\n88.595,0\n89.5375,0\n90.48,0\n91.4225,0\n92.365,0\n93.3075,0\n94.25,0\n95.1925,0\n96.135,0\n97.0775,0\n98.02,0\n98.9625,0\n99.905,0\n100.847,0\n101.79,0\n102.733,0\n103.675,0\n104.618,0\n105.56,0\n106.502,0\n107.445,0\n108.388,0\n109.33,0\n110.272,0\n111.215,0\n112.157,0\n"
    }
   ]
  }
 },
 "exceedance_table3_1": {
  "version": 1,
  "kind": "exceedance",
  "title": "Traffic mix of Table 3-1 with Eq 12 tails, exceedances at 25/50/75 MGT",
  "units": "us",
  "inputs": {
   "preset": "table3_1",
   "cov": 0.16,
   "mgt": [
    25,
    50,
    75
   ],
   "limits": [
    "75 kip",
    "85 kip",
    "102 kip"
   ],
   "classes": [
    {
     "table3_1_row": 1
    },
    {
     "table3_1_row": 2
    },
    {
     "table3_1_row": 3
    },
    {
     "table3_1_row": 4
    },
    {
     "table3_1_row": 5
    }
   ]
  }
 }
};
})((window.RI = window.RI || {}));
