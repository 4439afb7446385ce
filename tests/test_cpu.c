/* test_cpu.c - the CPU pipeline against hand-computed cases, independent
   re-derivations (brute force, double arithmetic, a per-pixel
   transliteration of the seed's GLSL) and invariants. One program in one
   translation unit: the tests live in tests/cpu/, a file a pass, and main
   below runs them in order (--only NAME: those whose name holds NAME). */
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "test.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cpu/helpers.c"
#include "cpu/ambient.c"
#include "cpu/levels.c"
#include "cpu/layers.c"
#include "cpu/blur.c"
#include "cpu/composite.c"
#include "cpu/sprites.c"
#include "cpu/hard.c"
#include "cpu/shade.c"
#include "cpu/bad_input.c"

int main(int argc, char **argv)
{
    const char *suite = test_args(argc, argv, "test_cpu");
    TEST(test_result_strings);
    TEST(test_offset_rounding_half_up);
    TEST(test_level_bounds_brute_force);
    TEST(test_ambient_u8_hand);
    TEST(test_ambient_u8_clamps_at_zero);
    TEST(test_ambient_u8_edge_clamp);
    TEST(test_ambient_u8_stride);
    TEST(test_ambient_f32_hand);
    TEST(test_ambient_f32_non_finite);
    TEST(test_ambient_f32_fast_matches_reference);
    TEST(test_seed_shader_preset);
    TEST(test_fast_matches_reference);
    TEST(test_fast_matches_reference_uniform);
    TEST(test_ambient_repeated_rows);
    TEST(test_sample_sets);
    TEST(test_tap_count_finishes);
    TEST(test_interleave_is_subsets);
    TEST(test_shimmer_is_zero);
    TEST(test_half_resolution);
    TEST(test_converged_reference);
    TEST(test_error_blur_levels);
    TEST(test_fast_path_adversarial);
    TEST(test_cpu_path);
    TEST(test_layer_spacing_matches_seed_scale);
    TEST(test_layer_spacing_hand);
    TEST(test_layer_spacing_double);
    TEST(test_layer_spacing_natural_depths);
    TEST(test_layer_spacing_float_division);
    TEST(test_layer_table_is_the_seed_look);
    TEST(test_layer_table_tiles);
    TEST(test_layer_table_flat_tiles);
    TEST(test_layer_table_from_its_plan);
    TEST(test_layer_patterns);
    TEST(test_blur_layer_table);
    TEST(test_layer_table_between_layers);
    TEST(test_bad_layer_tables);
    TEST(test_depth_layers);
    TEST(test_scroll_shifts_ambient);
    TEST(test_row_splits_match_whole);
    TEST(test_blur_weights);
    TEST(test_blur_hand);
    TEST(test_blur_constant_and_identity);
    TEST(test_blur_depth_aware);
    TEST(test_blur_f32_depth_aware);
    TEST(test_blur_strides);
    TEST(test_blur_fast_matches_reference);
    TEST(test_blur_ties_round_up);
    TEST(test_blur_depth_aware_hard);
    TEST(test_blur_kept_division);
    TEST(test_blur_past_the_swept_blocks);
    TEST(test_blur_depth_steps);
    TEST(test_blur_along_every_position);
    TEST(test_blur_columns_every_position);
    TEST(test_blur_columns_every_alignment);
    TEST(test_unshaded_rows);
    TEST(test_levels_halo_free);
    TEST(test_composite_rounding_exhaustive);
    TEST(test_composite_strength_tint);
    TEST(test_composite_formula);
    TEST(test_draw_sprites);
    TEST(test_sprite_cells_and_flips);
    TEST(test_threshold_on_a_level);
    TEST(test_flat_and_thin_images);
    TEST(test_huge_and_tiny_params);
    TEST(test_determinism);
    TEST(test_shade_matches_passes);
    TEST(test_shade_unshaded_rows);
    TEST(test_shade_errors);
    TEST(test_bad_ambient_params);
    TEST(test_bad_images);
    TEST(test_bad_blur);
    TEST(test_bad_composite_and_sprites);
    TEST(test_image_sizes);
    TEST(test_structs_in_outputs);
    TEST(test_overlap_exact);
    TEST(test_atlas_images);
    TEST(test_atlas_other_calls);
    return test_summary(suite);
}
