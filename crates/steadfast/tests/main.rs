//! The integration tests of this crate, gathered in one binary (one link
//! instead of one per file); each module is one former test file, named
//! after what it checks.

mod common;
mod dynamics_support;
mod motion_support;
mod region_support;
mod urdf_support;

mod body_poses;
mod boundary_band;
mod computational_outcomes;
mod doc_links;
mod dynamics_cases;
mod dynamics_errors;
mod dynamics_momentum_balance;
mod dynamics_table_6_2;
mod dynamics_trajectory;
mod equilibrium_region;
mod extreme_inputs;
mod fast_agreement;
mod fast_batch_screen;
mod fast_pricing;
mod fast_smoke;
mod footprint_relative_tolerances;
mod friction_rows;
mod geometry_cache;
mod ground_api;
mod guaranteed_reference;
mod guaranteed_region;
mod input_limits;
mod large_contact_sets;
mod layers;
mod library_page_snippets;
mod motion_errors;
mod motion_intervals;
mod motion_percentage;
mod motion_thesis;
mod mu_min;
mod percentage_case1;
mod percentage_cone;
mod percentage_exact_high_dim;
mod percentage_hit_and_run;
mod percentage_properties;
mod percentage_segment;
mod point_and_line_supports;
mod potential_properties;
mod robust_region;
mod scale_invariance;
mod scenario_text;
mod thesis_static;
mod urdf_errors;
mod urdf_icubes;
mod urdf_momentum_balance;
mod whole_scene_properties;
