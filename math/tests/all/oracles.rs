//! Every mirrored function has an independent oracle: a test against a value
//! its own f64 twin did not compute (a closed form evaluated differently, an
//! identity across modules, a quadrature, a finite difference on an analytic
//! surface, an independent algorithm). The f64 twin is the same formula, so
//! it cannot see a mistake in the formula (`math/src/twin.rs`); these can,
//! and `math/MUTANTS.md` measures how many they catch.
//!
//! The table below is checked against the registry both ways, and every test
//! it names must exist in the file of its module.

use agaa_math::registry::registry;

/// `(registry function, ["module::test", ...])`.
const ORACLES: &[(&str, &[&str])] = &[
    (
        "fd_lambert",
        &[
            "brdf_closed_form::fd_lambert_reflects_its_color_over_the_hemisphere",
            "brdf_furnace::lambert_part_of_the_furnace_is_the_diffuse_color",
        ],
    ),
    ("clamp_a2", &["brdf_closed_form::clamp_a2_keeps_the_documented_range"]),
    ("d_ggx", &["brdf_closed_form::d_ggx_is_walters_closed_form", "brdf::d_ggx_is_normalized"]),
    (
        "d_ggx_vec",
        &[
            "brdf_closed_form::d_ggx_vec_is_walters_d_at_the_angle_of_its_vectors",
            "brdf_closed_form::d_ggx_vec_agrees_with_d_ggx_where_the_cosine_is_accurate",
        ],
    ),
    ("vis_smith", &["brdf::vis_smith_is_smith_g1_product"]),
    ("vis_smith_joint_approx", &["brdf_closed_form::vis_smith_joint_approx_is_karis_expanded"]),
    ("f_schlick", &["brdf_closed_form::f_schlick_interior_is_the_lerp_by_powi_5"]),
    ("diffuse_color", &["brdf_closed_form::metallic_workflow_is_ue4s_lerp"]),
    ("specular_color", &["brdf_closed_form::metallic_workflow_is_ue4s_lerp"]),
    ("half_vector", &["brdf_closed_form::half_vector_bisects_at_half_the_angle"]),
    (
        "standard_shading",
        &[
            "brdf::standard_shading_is_lambert_plus_ggx_times_n_dot_l",
            "brdf_furnace::standard_shading_is_reciprocal",
            "brdf_furnace::white_furnace_specular_reflects_at_most_what_arrives",
        ],
    ),
    (
        "wrap_shading",
        &[
            "brdf_wrap::wrap_shading_is_greens_wrap_of_the_angle",
            "brdf_wrap::wrap_shading_without_wrap_is_lambert_and_its_known_values",
            "brdf_wrap::wrap_shading_reaches_exactly_to_cos_theta_minus_w",
        ],
    ),
    ("pow5", &["guard::pow5_is_x_to_the_fifth"]),
    ("normalize_or", &["guard::normalize_or_is_the_f64_direction_down_to_min_len2"]),
    (
        "orthonormal_tangent",
        &["guard::tangent_is_unit_and_orthogonal", "guard::orthonormal_tangent_at_the_axes_is_duffs_listing"],
    ),
    (
        "toksvig_a2",
        &[
            "toksvig::is_alpha2_plus_tan2_of_the_mean_angle",
            "toksvig::the_length_slack_is_exactly_two_to_the_minus_twenty",
        ],
    ),
    ("sggx_from_normal", &["sggx_closed_form::surface_lobes_have_their_normal_as_an_axis"]),
    ("sggx_add", &["sggx_closed_form::sggx_add_is_the_weighted_matrix_sum"]),
    ("sggx_quad", &["sggx_closed_form::sggx_quad_is_the_quadratic_form"]),
    ("sggx_sigma", &["sggx_closed_form::projected_area_of_d_is_sigma"]),
    (
        "sggx_d",
        &[
            "sggx_closed_form::d_is_the_inverse_form_for_glossy_and_rough_lobes",
            "sggx_closed_form::d_integrates_to_the_mean_projected_area",
            "sggx_closed_form::projected_area_of_d_is_sigma",
        ],
    ),
    (
        "sggx_d_adjugate",
        &[
            "sggx_closed_form::d_is_the_inverse_form_for_glossy_and_rough_lobes",
            "sggx_closed_form::projected_area_of_d_is_sigma",
        ],
    ),
    ("sggx_principal", &["sggx_eigen::principal_is_jacobis_top_eigenvector_in_the_hints_hemisphere"]),
    ("sggx_eigenvalues", &["sggx_eigen::eigenvalues_are_jacobis", "sggx_eigen::degenerate_spectra_match_jacobi"]),
    ("sggx_to_ggx", &["sggx_eigen::to_ggx_is_the_mean_tangent_ratio_of_jacobis_eigenvalues"]),
    ("sggx_to_ggx_aniso", &["sggx_eigen::to_ggx_aniso_is_jacobis_frame_and_ratios"]),
    (
        "sggx_specular",
        &[
            "sggx_closed_form::sggx_specular_is_heitz_model_with_schlick",
            "sggx::sggx_specular_of_a_surface_is_ue4_specular",
        ],
    ),
    ("aggregate_lobe_mean", &["aggregate::mean_lobe_is_the_normalized_mean_and_the_clamped_alpha"]),
    (
        "aggregate_lobe_toksvig",
        &[
            "aggregate::toksvig_lobe_at_a_length_is_the_tan2_of_its_mean_angle",
            "aggregate::both_ndf_modes_estimate_the_mixture",
        ],
    ),
    (
        "aggregate_lobe_sggx",
        &[
            "aggregate::sggx_lobe_of_two_tilted_lobes_is_its_closed_form",
            "aggregate::sggx_lobe_of_identical_samples_is_the_sample",
            "aggregate::both_ndf_modes_estimate_the_mixture",
        ],
    ),
    (
        "quad_mean_step",
        &[
            "kaplanyan::the_four_pixels_of_a_quad_agree_on_the_exact_mean",
            "kaplanyan::quad_mean_step_moves_half_the_derivative_by_parity",
        ],
    ),
    (
        "kaplanyan_hpp",
        &[
            "kaplanyan_surface::hpp_is_the_tangent_of_the_quad_normals_angle_in_the_fragments_frame",
            "kaplanyan_surface::the_chain_on_a_sphere_and_a_cylinder_follows_the_curvature",
            "kaplanyan_surface::a_cylinder_widens_across_its_axis_only",
        ],
    ),
    (
        "kaplanyan_rect",
        &[
            "kaplanyan_surface::the_chain_on_a_sphere_and_a_cylinder_follows_the_curvature",
            "kaplanyan::rect_and_alpha_at_documented_values",
        ],
    ),
    (
        "kaplanyan_a2",
        &[
            "kaplanyan_surface::the_chain_on_a_sphere_and_a_cylinder_follows_the_curvature",
            "kaplanyan_surface::a_tight_curve_is_capped_at_the_seeds_footprint",
            "kaplanyan::rect_and_alpha_at_documented_values",
        ],
    ),
    ("cluster_distance", &["cluster::distance_at_documented_values", "cluster::distance_is_a_metric"]),
    ("meta_pack", &["cluster::metadata_layouts_are_the_documented_bits"]),
    ("meta_aggregate", &["cluster::metadata_layouts_are_the_documented_bits"]),
    ("meta_model", &["cluster::metadata_layouts_are_the_documented_bits"]),
    (
        "oct_encode",
        &[
            "packing_oct::oct_encode_of_points_known_by_hand",
            "packing_oct::oct_encode_is_the_face_map_and_its_l1_geometry",
            "packing_oct::oct_decode_of_oct_encode_is_the_direction",
        ],
    ),
    (
        "oct_decode",
        &[
            "packing_oct::oct_decode_is_the_face_map_and_unit",
            "packing_oct::oct_decode_of_points_known_by_hand_and_its_clamp",
            "packing_oct::oct_decode_of_oct_encode_is_the_direction",
        ],
    ),
    (
        "pack_r11g11b10",
        &[
            "packing_r11g11b10::pack_returns_every_finite_code_and_never_writes_exponent_31",
            "packing_r11g11b10::pack_rounds_midpoints_to_even_and_neighbours_to_the_nearer",
            "packing_r11g11b10::pack_clamps_negative_and_nan_to_zero",
            "packing_r11g11b10::channels_sit_in_their_documented_bits",
            "packing_r11g11b10::pack_is_the_nearest_code_of_random_colors",
        ],
    ),
    (
        "pack_r11g11b10_dithered",
        &[
            "packing_r11g11b10::dithered_codes_average_to_within_a_step_over_twice_the_count",
            "packing_r11g11b10::dithered_pack_is_the_nearest_pack_where_it_documents_so",
        ],
    ),
    (
        "unpack_r11g11b10",
        &[
            "packing_r11g11b10::unpack_is_the_small_float_definition_on_every_code",
            "packing_r11g11b10::channels_sit_in_their_documented_bits",
        ],
    ),
    (
        "unorm_bits",
        &[
            "packing_unorm::unorm_bits_returns_every_code",
            "packing_unorm::unorm_bits_is_the_nearest_code",
            "packing_unorm::unorm_bits_saturates_and_clamps_the_width",
        ],
    ),
    (
        "unorm_value",
        &["packing_unorm::unorm_value_is_the_quotient_on_every_code", "packing_unorm::unorm_bits_returns_every_code"],
    ),
    (
        "f16_bits",
        &[
            "packing_f16::f16_bits_returns_every_finite_code_and_the_infinities",
            "packing_f16::f16_bits_rounds_midpoints_to_even_and_neighbours_to_the_nearer",
            "packing_f16::f16_bits_of_nan_is_a_quiet_nan_and_tiny_values_are_signed_zeros",
            "packing_f16::f16_bits_is_the_nearest_code_of_random_f32",
        ],
    ),
    ("f16_value", &["packing_f16::f16_value_is_the_binary16_definition_on_every_code"]),
    (
        "light_falloff",
        &[
            "light::falloff_is_the_windowed_inverse_square_closed_form",
            "light::falloff_is_exactly_zero_from_the_radius_on",
            "light::falloff_without_a_radius_is_the_inverse_square_law",
            "light::falloff_decreases_with_distance",
        ],
    ),
    ("view_position", &["view::position_projects_back_to_its_pixel"]),
    ("tonemap_karis", &["tonemap::tone_map_and_inverse_are_karis_closed_forms"]),
    ("tonemap_karis_inv", &["tonemap::tone_map_and_inverse_are_karis_closed_forms", "tonemap::inverse_round_trips"]),
    (
        "gbuffer_encode",
        &[
            "gbuffer_codec::encode_writes_the_documented_words",
            "gbuffer_codec::decode_of_encode_is_the_sample_within_each_fields_quantization",
        ],
    ),
    (
        "gbuffer_decode",
        &[
            "gbuffer_codec::decode_reads_the_documented_words",
            "gbuffer_codec::decode_of_encode_is_the_sample_within_each_fields_quantization",
        ],
    ),
    ("gbuffer_depth", &["gbuffer_codec::field_accessors_read_the_documented_words"]),
    ("gbuffer_normal", &["gbuffer_codec::field_accessors_read_the_documented_words"]),
    ("gbuffer_a2_widened", &["gbuffer_codec::field_accessors_read_the_documented_words"]),
    ("gbuffer_shading_model", &["gbuffer_codec::field_accessors_read_the_documented_words"]),
    ("gbuffer_emissive", &["gbuffer_codec::field_accessors_read_the_documented_words"]),
    ("gbuffer_emissive_bits", &["gbuffer_codec::field_accessors_read_the_documented_words"]),
    (
        "material_normal",
        &[
            "material::material_normal_is_the_map_value_rotated_into_the_tangent_frame",
            "material::material_normal_guards_give_the_documented_fallbacks",
        ],
    ),
    ("material_a2", &["material::material_a2_is_r_to_the_fourth_widened_by_the_closed_forms"]),
    ("material_sample", &["material::material_sample_holds_the_material_the_frames_normal_and_r_to_the_fourth"]),
];

/// The source of each test module, to check that a named test exists.
const SOURCES: &[(&str, &str)] = &[
    ("aggregate", include_str!("aggregate.rs")),
    ("brdf", include_str!("brdf.rs")),
    ("brdf_closed_form", include_str!("brdf_closed_form.rs")),
    ("brdf_furnace", include_str!("brdf_furnace.rs")),
    ("brdf_wrap", include_str!("brdf_wrap.rs")),
    ("cluster", include_str!("cluster.rs")),
    ("gbuffer_codec", include_str!("gbuffer_codec.rs")),
    ("guard", include_str!("guard.rs")),
    ("kaplanyan", include_str!("kaplanyan.rs")),
    ("kaplanyan_surface", include_str!("kaplanyan_surface.rs")),
    ("light", include_str!("light.rs")),
    ("material", include_str!("material.rs")),
    ("packing_f16", include_str!("packing_f16.rs")),
    ("packing_oct", include_str!("packing_oct.rs")),
    ("packing_r11g11b10", include_str!("packing_r11g11b10.rs")),
    ("packing_unorm", include_str!("packing_unorm.rs")),
    ("sggx", include_str!("sggx.rs")),
    ("sggx_closed_form", include_str!("sggx_closed_form.rs")),
    ("sggx_eigen", include_str!("sggx_eigen.rs")),
    ("tonemap", include_str!("tonemap.rs")),
    ("toksvig", include_str!("toksvig.rs")),
    ("view", include_str!("view.rs")),
];

#[test]
fn every_registry_function_has_an_oracle_and_every_oracle_a_function() {
    let mut problems = Vec::new();
    for e in registry() {
        match ORACLES.iter().find(|(f, _)| *f == e.name) {
            None => problems.push(format!("{}: no oracle (add a test and a row here)", e.name)),
            Some((_, [])) => problems.push(format!("{}: empty oracle list", e.name)),
            _ => {}
        }
    }
    for (f, _) in ORACLES {
        if !registry().iter().any(|e| e.name == *f) {
            problems.push(format!("{f}: has oracles but is not in the registry"));
        }
        if ORACLES.iter().filter(|(g, _)| g == f).count() > 1 {
            problems.push(format!("{f}: listed twice"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn every_named_oracle_test_exists() {
    let mut missing = Vec::new();
    for (f, tests) in ORACLES {
        for t in *tests {
            let (module, name) = t.split_once("::").unwrap_or(("", t));
            let found =
                SOURCES.iter().find(|(m, _)| *m == module).is_some_and(|(_, src)| src.contains(&format!("fn {name}(")));
            if !found {
                missing.push(format!("{f}: {t} not found in math/tests/all/{module}.rs"));
            }
        }
    }
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}
