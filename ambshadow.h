/* ambshadow.h - v0.23 - 2D ambient shadows for layered 2D scenes - MIT licence, see end of file

   Layers and sprites that stand in front of others cast soft, slightly
   dropped shadows onto what lies behind them: the 2D cousin of screen-space
   ambient occlusion. "The seed" below is its source: JC's blog post "2D
   Ambient Shadows" (TriangularPixels, 2008) and its GLSL ambient shader;
   the defaults are the seed's values, and ambs_ambient_seed_shader() gives
   its shader's exact geometry.

   Newcomers: section 2 is the whole CPU pipeline (one call, or the passes
   in twenty lines), section 4 the same on the GPU; section 3 says which
   depth gaps cast shadows; section 9 is the map of the implementation.

   ======================================================================
   1. COMPILING & LINKING
   ======================================================================
   In exactly one C or C++ file:

       #define AMBSHADOW_IMPLEMENTATION
       #include "ambshadow.h"

   Everywhere else just #include "ambshadow.h". C99 or C++11 or later.
   The implementation uses <math.h> (floor, ceil, exp): link with -lm.
   Do not build it with -ffast-math: the float path's NaN rules need IEEE
   comparisons. Call it in the default float rounding (to nearest): the
   depth-aware blur's kernels divide in floats.

   ======================================================================
   2. USAGE (the whole CPU pipeline)
   ======================================================================
   One call, every default (the seed's values, sigma 2 blur, full shade):

       ambs_shade_desc d = {0};  // C++: = {} (g++ -Wextra warns of {0}'s missing fields)
       d.depth = depth;  d.colour = colour;  d.out = final_rgba;  // W*H, W*H*4
       d.width = W;  d.height = H;
       d.scratch_size = ambs_shade_scratch_size(NULL, W, 0);
       d.scratch = malloc(d.scratch_size);          // once; yours to keep
       if ((r = ambs_shade(&d)) != AMBS_OK) ... ambs_result_string(r)

   (d.ambient, d.blur, d.composite: your plans; ambs_shade_rows for a job
   system.) Quality: ambs_quality_apply(AMBS_QUALITY_MEDIUM, &ap, &bp) on
   your params before the plans (section 3 says which level when; an
   interleaved plan wants plan.pattern_x/y = your camera's scroll each
   frame). The passes one by one, with your own parameters:

       ambs_ambient_params ap = ambs_ambient_default();  // seed values
       ambs_blur_params    bp = ambs_blur_default();     // sigma 2 px
       ap.layer_spacing = 64;       // YOUR layers' spacing (section 3), or
       // static const unsigned char mine[] = {0, 30, 100, 180, 250};
       // ap.layers = bp.layers = mine;            // YOUR layers' depths,
       // ap.layer_count = bp.layer_count = 5;    // for both passes
       ambs_ambient_plan   plan;
       ambs_blur_plan      blur;
       ambs_composite_params cp = ambs_composite_default();
       ambs_result r;

       if ((r = ambs_ambient_plan_init(&plan, &ap)) != AMBS_OK ||
           (r = ambs_blur_plan_init(&blur, &bp)) != AMBS_OK) {
           fprintf(stderr, "ambshadow: %s\n", ambs_result_string(r));
           return 1;
       }
       // your buffers, W*H bytes each (colour W*H*4): {pixels, W, H, stride}
       ambs_image d = {depth, W, H, 0}, c = {colour, W, H, 0};   // 0: packed
       ambs_image a = {raw, W, H, 0}, t = {tmp, W, H, 0}, b = {blurred, W, H, 0};
       ambs_image f = {final_rgba, W, H, 0};
       // every frame:
       memset(depth, 0, W * H);                         // background = 0
       memset(colour, 0, W * H * 4);                    // or your background
       ambs_draw_sprites(sprites, nsprites, c, d);
       ambs_ambient_u8(&plan, d, a);
       ambs_blur_u8(&blur, a, d, t, b);                 // d: depth-aware levels
       ambs_composite(&cp, c, b, f);

   Each call returns AMBS_OK or an error code (section 7). Every pass takes
   its pictures as ambs_image (pixels, width, height, stride in bytes, 0
   meaning packed; ambs_image_make for read-only pixels), inputs first,
   then outputs, then rows y0, y1 where a _rows call takes them. No CPU
   call allocates (ambs_ambient_converged, a measuring call, aside); plans
   are plain structs. Stack, for a job system's threads: ambs_shade_rows
   and the blur run on a thread of 36 KB, the ambient passes on 52 KB,
   the composite on 12 KB (x86-64, gcc or clang -O2, every level, a layer
   table and the seed's geometry at 8K; tests/test_stack.c holds it).

   Every function, by task:
     set up        ambs_ambient_default, ambs_ambient_seed_shader,
                   ambs_ambient_plan_init, ambs_blur_default,
                   ambs_blur_plan_init, ambs_composite_default,
                   ambs_quality_apply / _name / _description,
                   ambs_sample_set, ambs_seed_samples, ambs_depth_layers
     a whole frame ambs_shade, ambs_shade_rows, ambs_shade_scratch_size
     pass by pass  ambs_image_make; ambs_draw_sprites; ambs_ambient_u8
                   (_rows, _reference, _reference_rows); ambs_blur_u8
                   (_h_rows, _v_rows, _reference); ambs_composite (_rows,
                   _reference, _reference_rows)
     float depth   ambs_ambient_f32 (_rows, _reference, _reference_rows),
                   ambs_blur_f32
     half size     ambs_downsample_u8, ambs_upsample_u8 (_rows)
     measure       ambs_ambient_converged, ambs_measure_error, ambs_cpu_path,
                   ambs_result_string
     GL (section 4) ambs_gl_create / _destroy / _resize / _prepare,
                   ambs_gl_clear, ambs_gl_draw_sprites,
                   ambs_gl_sprite_framebuffer, ambs_gl_framebuffer,
                   ambs_gl_run_passes, ambs_gl_ambient / _blur / _composite,
                   ambs_gl_show, ambs_gl_texture_from_rgba, ambs_gl_texture,
                   ambs_gl_upload, ambs_gl_read, ambs_gl_delete_texture,
                   ambs_gl_shader_text

   ======================================================================
   3. THE PIPELINE
   ======================================================================
     a. colour + depth pass  ambs_draw_sprites: RGBA8 sprites, back to front,
                             "over" blended into an RGBA8 colour image and,
                             alpha-tested, into an 8-bit depth image.
     b. ambient pass         ambs_ambient_u8 (8-bit depth, exact integers) or
                             ambs_ambient_f32 (float depth, the seed's float
                             expressions) -> the raw ambient map.
     c. blur                 ambs_blur_u8: separable Gaussian, optionally
                             depth-aware (no bleeding across layer edges).
     d. composite            ambs_composite: colour x blurred ambient,
                             replacing, or over what the output holds.

   Which gaps cast. A pixel is shaded by samples of its neighbourhood that
   are nearer than it by more than threshold and less than cutoff (depth
   units), each the more the closer it is in depth. The seed's values
   (threshold 0.01, cutoff 0.08: 2.55 and 20.4 levels) are made for
   layers 4 levels apart; with them a caster 1 to 5 layers nearer casts,
   darkest at 1 layer (16.4/255 a sample), and 6 or more layers cast
   nothing. Your layers are whatever numbers you picked: set
   ambs_ambient_params.layer_spacing to the difference between adjacent
   layers (64 for layers at 0, 64, 128, 192; with the default those cast
   NOTHING) and threshold and cutoff act on your gaps as on the seed's:
   the same bytes as the same layers 4 apart. Layers at uneven depths
   (0, 30, 100, 180, 250) take a layer table instead: ambs_ambient_params
   .layers lists them back to front, and a gap counts in layers however
   far apart they are (layer i is compared as the seed's level 4 i; a
   depth between two listed layers as its linear share of the gap, rounded
   half up; below the first as the first, above the last as the last): the
   same bytes as the same layers 4 apart, on every path of the ambient
   pass. It costs time: the CPU ambient maps every level it reads through
   the table, a tile at a time (a tile of one depth is set whole, but the
   table-less pass skips more: make bench times the scene with a table and
   without); evenly spaced layers want layer_spacing, which is free.
   Two passes still read your map's raw levels, not layers: a half-
   resolution plan's upsample picks the candidate of nearest raw depth,
   and the depth-aware blur compares raw levels within its tolerance
   (0.01 is 2 levels): give it the same table (ambs_blur_params.layers,
   layer_count) and its tolerance stays below the table's smallest gap,
   so that every listed layer is a surface of its own (the bytes of the
   same layers 4 apart again), else two layers that close blur as one.
   ambs_depth_layers reads a map's own layer set. Raise cutoff to let
   farther layers cast; raise threshold so that near-equal depths do not
   shade.

   Quality. The seed's 16 fixed points are one estimate of an average over
   the sample disc; ambs_ambient_converged computes that average itself
   (the converged reference), and docs/bench.md measures every setting's
   time and its error against it, blurred by ambs_blur_f32 with the
   Gaussian of the same sigma (depth-aware for a depth-aware level; the
   seed's own set: about 5 levels mean error over the shaded pixels after
   the blur, on the 1080p scene). The levels (AMBS_QUALITIES,
   ambs_quality_apply):
     SEED    the seed's points, the defaults: its look exactly, halos
             included (the plain blur darkens a caster's own edge).
     LOW     4 taps a pixel, interleaved, box blur: a quarter of the
             taps. Handhelds, 4K on weak GPUs.
     MEDIUM  the same 4 taps, the Gaussian.
     HIGH    8 taps interleaved from 32 points.
     ULTRA   16 taps interleaved from 64 points: SEED's taps.
   LOW..ULTRA blur depth-aware (depth_tolerance 0.01): no halo where
   layers lie more than the tolerance apart (2 levels; the seed's are 4):
   depths within it count as one surface, and a chain of them (36, 38,
   40) passes shade along, one pass a step. A depth that changes from
   pixel to pixel (noise, dithering) leaves the depth-aware blur few taps,
   and the interleaved pattern shows (there, measured: several times
   SEED's error): give such a map SEED or a plain blur. docs/bench.md has
   every level's time, error (against the converged reference blurred by
   the Gaussian of the same sigma, depth-aware for LOW..ULTRA) and halo,
   measured. The interleaved levels need the blur: with sigma 0 take the
   16-point spiral instead (ambs_sample_set(16): the seed's cost, a third
   of its raw error).
   Interleaved: the 4 pixels of each 2x2 tile take 4 different subsets, and
   the blur averages them; set plan.pattern_x/y to your camera's scroll in
   pixels each frame so the pattern stays on the world (no crawl), and with
   a layer table plan.layer_pattern_x/y[i] to layer i's own scroll less the
   camera's, so that it stays on every layer of a parallax. Half
   resolution (ambs_downsample_u8, the ambient of the half-size map,
   ambs_upsample_u8; on GL one ambs_gl_ambient) measured slower and worse
   than interleaving at the same taps, so no level uses it.

   ======================================================================
   4. THE GL PATH
   ======================================================================
   The same passes as GLSL, run by small helpers, for GL 3.3 core and
   GLES 3.0 / WebGL2 (GLSL "#version 330 core" and "#version 300 es"; any
   later version line works too). GLSL 1.20 / ES 1.00 are not offered:
   the passes rely on texelFetch, ints and highp floats exact to 2^24 (the
   blur's sums, its depth-aware division), which those versions lack or
   leave to mediump.
   No GL header and no loader: hand over a getProcAddress, e.g.

       ambs_gl *gl;
       ambs_gl_desc desc = {0};       // C++: = {}
       ambs_gl_passes passes = {0};   // zero = default: seed plan, sigma 2 (C++: = {})
       desc.get_proc_address = glfwGetProcAddress;
       if (ambs_gl_create(&gl, &desc, log, sizeof log) != AMBS_OK) ... log
       ambs_gl_resize(gl, W, H);                     // and on every resize
       passes.ambient = &plan;                       // the CPU path's plans
       passes.composite = &cp;                       // cp.blend = AMBS_BLEND_OVER
                                                     // keeps your background
       // per frame:
       passes.target.fb_width = fb_w;                // the window's size
       passes.target.fb_height = fb_h;
       ambs_gl_clear(gl, transparent, 0);
       ambs_gl_draw_sprites(gl, sprites, n, 1);      // ambs_sprite.texture
       ambs_gl_run_passes(gl, &passes);              // ambient, blur, composite

   or define AMBSHADOW_GL_DIRECT where the gl* functions are already
   declared (a loader's header, glcorearb.h with GL_GLEXT_PROTOTYPES).
   AMBSHADOW_NO_GL leaves the GL part out. Rectangles (ambs_gl_target)
   are top-left, +y down, like the rest of the library; the helpers turn
   them into GL viewports. examples/game.c is a whole game loop: its own
   background, its own layer numbers, the shadows over its frame.

   Your own sprite renderer (atlases, transforms, your shaders) draws
   colour and depth in one draw instead of ambs_gl_draw_sprites: bind
   ambs_gl_sprite_framebuffer(gl) (COLOUR at location 0, DEPTH at 1), a
   viewport of the context's size, and the blending that makes depth
   write-or-keep while colour goes "over":

       glEnable(GL_BLEND);
       glBlendEquation(GL_FUNC_ADD);
       glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA,
                           GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

   and give your fragment shader the two outputs of AMBS_GL_FS_GAME_SPRITE
   (ambs_gl_shader_text):

       layout(location = 0) out vec4 o_colour;  // the sprite's colour
       layout(location = 1) out vec4 o_depth;   // vec4(layer / 255, 0, 0,
                                                //      alpha >= 128 ? 1 : 0)

   (the whole AMBS_GL_FS_GAME_SPRITE text defines the ambs_level it uses).
   Your vertex shader maps screen pixels, top-left origin and +y down, to
   clip space as (2 x / W - 1, 1 - 2 y / H): the framebuffer's row 0 is
   the bottom, as GL's. Then ambs_gl_run_passes as above. With nearest
   sampling at whole-pixel positions it is ambs_gl_draw_sprites's frame
   byte for byte (tested).

   Textures: the context's screen-sized maps follow GL (row 0 = bottom);
   ambs_gl_upload / ambs_gl_read flip to and from the CPU convention, so
   the same parameters give the same picture on screen in both paths.
   Sprite textures are images as loaded (row 0 = the sprite's top). A
   caller's own depth or colour texture must be of the context's size; its
   filter and wrap modes do not matter (the passes read through their own
   NEAREST, CLAMP_TO_EDGE sampler object, bound on units 0..2).

   Exactness: the 8-bit ambient, both blurs, the composite and the depth
   pass give the CPU reference's bytes (tests/test_gl.c reads every pass
   back, on llvmpipe in CI, and in headless Chromium's WebGL2). The colour
   "over" of ambs_gl_draw_sprites and the composite's AMBS_BLEND_OVER are
   GPU blending, each blend within 1 level of the CPU's: a pixel that k
   translucent sprites covered, within k (the error beneath carries on,
   scaled by 1 - alpha; opaque and transparent sprites exact; two stacked
   measured 2 on llvmpipe). The float ambient pass is
   written in 8 bits: within 1 level of the CPU float path rounded to 8 bits.
   GLSL does not promise IEEE NaN or denormals: NaN or infinite float
   depths give the driver's answer on the GPU (the CPU's rule, section 8,
   is only promised by ambs_ambient_f32), and a GPU that flushes
   denormals to zero may differ where a difference is below 2^-126.

   State: every helper saves and restores what it touches: program, draw
   and read framebuffers, viewport, active texture unit and the 2D texture
   and sampler bound on units 0..2, VAO, array, pixel-pack and pixel-unpack
   buffers, all pack/unpack pixel-store values, blend enable, functions and
   equations, depth/stencil/scissor/cull/dither/rasterizer-discard enables
   and the colour mask, each draw buffer's own (up to 8; GL 3.0, blend
   functions GL 4.0, GLES 3.2) and each viewport's own with its scissor
   enable (up to 16; GL 4.1), by core calls only: with
   AMBSHADOW_GL_DIRECT, or from GLES 3.0/3.1's and GL 3.3's extensions,
   those come back as the first's; on desktop GL also the SWAP_BYTES and
   LSB_FIRST pixel-store values, the COLOR_LOGIC_OP enable and the
   polygon mode (FILL for our draws). The caller's own target keeps what
   only it can mean: its sRGB conversion (GL_FRAMEBUFFER_SRGB) and multisampling apply
   to the composite as to any draw there. A name the caller deleted
   meanwhile (e.g. a program deleted while current) is left unbound. The
   helpers never call glGetError (that would eat the caller's errors). A chain
   (ambs_gl_run_passes) saves and restores once. A caller that resets its
   own state after our calls (as sokol_gfx asks) sets
   ambs_gl_desc.caller_resets_state: then nothing is saved or restored.

   ======================================================================
   5. CONFIGURATION MACROS (define before the #include)
   ======================================================================
     AMBSHADOW_IMPLEMENTATION  emit the implementation in this file
     AMBSHADOW_STATIC          make every function static to this file
     AMBSHADOW_DEF             storage class of the API (default extern)
     AMBSHADOW_ASSERT(x)       internal invariant checks (default assert.h)
     AMBSHADOW_MALLOC(sz) / AMBSHADOW_FREE(p)
                               define both or neither (the GL context and
                               ambs_ambient_converged allocate; no other
                               call does)
     AMBSHADOW_MAX_DIMENSION   largest accepted width or height (1 << 15)
     AMBSHADOW_NO_GL           leave out the GL helpers and shaders
     AMBSHADOW_NO_SIMD         no vector kernels: the scalar fast path
                               (else SSE2 on x86-64, AVX2 or AVX-512BW
                               where the CPU has them, NEON on ARM, SIMD128
                               under emscripten -msimd128; ambs_cpu_path()
                               says which)
     AMBSHADOW_NO_RUNTIME_DISPATCH  no AVX2 or AVX-512 kernels unless the
                               compiler targets them (-mavx2, -mavx512bw);
                               otherwise an x86-64 build with Clang,
                               MSVC or GCC 5+ (AVX-512: GCC 7+, MSVC
                               2019+) carries them beside SSE2 and asks
                               the CPU at each call
     AMBSHADOW_NO_AVX512       no AVX-512 kernels (AVX2 stays)
     AMBSHADOW_HEADER_FILE     this file's name as the implementation
                               includes itself, once per vector target,
                               to compile its kernels (default
                               "ambshadow.h"; define it, quoted, if you
                               rename the file: the name as found from
                               this file's own folder, not the path you
                               include it by)
     AMBSHADOW_GL_DIRECT       call the gl* functions the caller declares
                               instead of loading them (section 4)

   ======================================================================
   6. CONVENTIONS
   ======================================================================
   - Images (ambs_image) are W x H with a row stride in BYTES (0: packed);
     memory row 0 is the TOP of the screen. One argument order everywhere:
     the context, plan or params, the inputs (images, sprites), the output
     images, then y0, y1 (ambs_gl_create, which makes the context, takes
     where to put it first, as constructors do).
     Depth and ambient maps are 1 byte per pixel (or 1 float for float
     depth), colour is RGBA8, straight (not premultiplied) alpha.
   - Every geometric parameter is in pixels of the depth map, +x right,
     +y DOWN. Depth 255 (1.0) is nearest the viewer, 0 the background.
   - Sampling is nearest with clamp to edge at INTEGER offsets, computed once
     by ambs_ambient_plan_init:  o_i = floor(offset + s_i * spread + 0.5)
     per axis (round half up), evaluated in double from the float inputs.
     That is exactly where a GL nearest-filtered lookup at a texel centre
     lands, and it makes the result translation-equivariant: scrolling the
     depth map by whole pixels scrolls the ambient map (away from borders).
   - The seed's 16 Poisson points (ambs_seed_samples()) are stored in this +y
     down convention: the seed's y negated.
   - ambs_ambient_seed_shader(W, H) converts the seed shader's UV geometry
     (spread 0.007, offset (0.001, 0.003), GL +y up, anisotropic on a
     non-square screen) into these pixel units for a W x H screen.
   - Defaults, one rule: a struct that describes a call (ambs_shade_desc,
     ambs_gl_desc, ambs_gl_passes, ambs_gl_target) may be zeroed, and every
     zero field means its default (a NULL plan: the defaults' plan), the
     one field it cannot default aside: ambs_gl_desc's loader. A
     parameter struct (ambs_ambient_params, ambs_blur_params,
     ambs_composite_params) starts from its ambs_*_default(); its zero is a
     value like any other (no samples and zero strength are refused, sigma
     0 is no blur), never "default".

   ======================================================================
   7. ERRORS
   ======================================================================
   Every call validates all of its input first and returns an ambs_result;
   on any error it writes nothing, and no input makes it crash.
   ambs_result_string(r) gives a readable sentence. Rejected: NULL pointers,
   width/height <= 0 or above AMBSHADOW_MAX_DIMENSION, the images of one
   call of different sizes, stride < 0 or smaller than a row, a float
   stride or pointer not aligned to float, extents that overflow size_t,
   bad row ranges, an output sharing a byte with an input it must not
   (images side by side in one buffer, an atlas, share none), NaN or
   infinite parameters, 0 <= threshold < cutoff <= 1 violated,
   layer_spacing outside 0..255, strength outside (0, 1], sample
   count outside 1..AMBS_MAX_SAMPLES (1..16 with the seed table; a quarter
   of that interleaved), interleave or half_resolution not 0 or 1, sample
   points outside [-1, 1], spread < 0, |offset| or spread above
   AMBS_MAX_SHIFT pixels, sigma outside 0..AMBS_MAX_BLUR_RADIUS/3,
   depth_tolerance outside [0, 1], bad sprites, a sprite whose pixels lie
   in a target it is drawn into (AMBS_ERR_OVERLAP: it would read what the
   call drew).

   Plans are public structs. Every call that takes one checks all of it,
   so an edited plan is refused or gives the reference's bytes on every
   path, never a signal (tests/fuzz/fuzz_plans.c puts random bytes in
   every field). AMBS_ERR_BAD_PLAN where one of these rules is broken, the
   field's own code where a value is outside its parameter's range:
     ambs_ambient_plan: count 1..AMBS_MAX_SAMPLES (a quarter with
       interleave); interleave and half_resolution 0 or 1; each dx, dy
       within +-(2 AMBS_MAX_SHIFT + 1); threshold, cutoff as the params'
       (0 <= threshold < cutoff <= 1), layer_spacing 1..255; layer_count 0
       or 1..AMBS_MAX_LAYERS with layers[0..count-1] strictly increasing
       and layer_spacing 4 (else AMBS_ERR_BAD_LAYERS); and level_min,
       level_max, cutoff_q, depth_scale, tap_weight and level_of exactly
       what ambs_ambient_plan_init derives from those; layer_pattern_x/y
       0 past layer_count (all of them without a table). dx, dy,
       pattern_x, pattern_y and layer_pattern_x/y are yours to edit;
       change the rest through ambs_ambient_plan_init.
     ambs_blur_plan: radius 0..AMBS_MAX_BLUR_RADIUS; weight[0..2 radius]
       each 0..65536, summing to 65536; depth_aware 0 or 1;
       tolerance_levels 0..255; a depth-aware plan's centre weight
       (weight[radius], the one tap always kept) above 0.
   ambs_shade takes full-size ambient plans (a half-resolution one:
   AMBS_ERR_HALF_RESOLUTION; run ambs_downsample_u8, ambs_ambient_u8 and
   ambs_upsample_u8 for it). A blur plan whose centre weighs all 65536
   (sigma 0: no blur) costs one copy (ambs_shade composites the raw
   ambient). ambs_measure_error: a NaN in the reference gives NaN max,
   means and PSNR.

   The GL helpers add: a GL function missing, a shader that does not
   compile (the log is returned with its #version line), an incomplete
   framebuffer (ours, or a caller's target: AMBS_ERR_GL_FRAMEBUFFER,
   nothing drawn), passes before ambs_gl_resize, texture or framebuffer
   names GL does not know, sizes above GL_MAX_TEXTURE_SIZE (resize and
   sprite textures, before any GL call), rectangles outside their
   framebuffer, a blend mode out of range. A failed ambs_gl_resize keeps
   the targets the context had. The helpers never call glGetError (it
   would take your errors from you), so a driver out of memory shows as an
   incomplete framebuffer where there is one (ambs_gl_resize) and otherwise
   only in your glGetError (ambs_gl_texture_from_rgba returns AMBS_OK with
   GL_OUT_OF_MEMORY queued). ambs_gl_destroy is free(): NULL is
   harmless, a second call on one context is not.

   ======================================================================
   8. EXACTNESS
   ======================================================================
   The formulas every path computes, operation for operation (8-bit and
   float ambient, blur, composite, half resolution), are the appendix at
   the end of this file, after the implementation: "APPENDIX: SECTION 8".
   docs/exactness.md says what the tests prove of them.

   ======================================================================
   9. THE IMPLEMENTATION, BLOCK BY BLOCK
   ======================================================================
   After the declarations the implementation runs in pipeline order, one
   block per pass, each opened by a banner "[N] NAME" (search for "[5] BLUR")
   that lists what is inside and where its GLSL and its tests are. Within
   a pass: its checks, its scalar reference (the truth), its kernel
   (written once, compiled per vector target) and its driver.
     [0]  common: the seed's samples, result strings, input checks
     [1]  the op layer and the CPU dispatch: targets and their operations
     [2]  sprites: the colour + depth pass        tests/cpu/sprites.c
     [3]  ambient, 8-bit                          tests/cpu/ambient.c, layers.c
     [4]  ambient, float                          tests/cpu/ambient.c
     [5]  blur, plain and depth-aware             tests/cpu/blur.c
     [6]  composite                               tests/cpu/composite.c
     [7]  the fused call, ambs_shade              tests/cpu/shade.c
     [8]  half resolution                         tests/cpu/levels.c
     [9]  quality levels, the converged reference, the error: levels.c
     [10] GL: every pass's GLSL, the context, the GL passes: tests/test_gl.c
     [11] the targets: the kernels of [3]..[6] compiled once per target
   Hard cases and bad input for every pass: tests/cpu/hard.c, bad_input.c.

   ======================================================================
   10. REVISIONS
   ======================================================================
   (one line each; the commits say the rest)
     0.23 2026-12-25  down the columns the blur's blocks fall on whole vectors of the source's
                      addresses (a row's second block at the first): with malloc's 16-byte
                      alignment every tap's load had crossed two cache lines, now only the
                      first and last blocks' do;
                      on AVX-512 the kept kernel sums each tap with its twin as a byte pair
                      (pairsum8); the depth-aware blur about 5% faster, the same bytes
     0.22 2026-12-25  the depth-aware blur's kept weights six terms at a time from 64-entry
                      tables (AVX-512), its kept kernel compiled for sigma 2's radii there:
                      about 5% faster (1.79x the plain blur, now about 1.7x), the same bytes;
                      11% more code at gcc -O2 (the AVX-512 kernel's copies)
     0.21 2026-12-25  ambs_gl_resize draws the named levels' ambient and blur passes once over
                      the new maps' first texel (SEED's first frame on llvmpipe 1.1-1.6x its
                      steady frames, was 1.6-2.2x); the GL state saved per draw buffer and
                      per viewport too (they all came back as the first's)
     0.20 2026-12-25  ambs_blur_f32 takes the depth and blurs a depth-aware plan depth-aware
                      (it blurred it plainly): the reference a level's map is measured against
     0.19 2026-12-25  a layer table's levels mapped 64 depths at a time (all but SSE2), its
                      tiles of one depth set whole: its ambient about twice as fast; every
                      call's overlap test exact for images of one stride (atlases); the
                      blur's flags along a row without a branch (the plain blur 7 % faster);
                      on AVX-512 the composite into its own out untested (13 % faster)
     0.18 2026-12-24  the depth-aware blur's kept weights four taps at a time from a 16-entry
                      table (all but SSE2), a symmetric plan's terms two at a time with twins
     0.17 2026-12-21  the vertical blur finds each block's last shaded row and (depth-aware) its
                      last depth step a row at a time for the whole row, in one loop; along a
                      row each block's flags (all 255, a depth edge) 64 blocks ahead
     0.16 2026-12-21  ambs_shade tests a band's rows all 255 once and blurs only the rows that
                      can be shaded; the depth-aware division by IEEE division (not ARMv7); GL
                      remembers a program the driver refuses; sigma 64/3 taken
     0.15 2026-12-21  ambs_shade keeps the ambient's state in its scratch (its stack 57 -> 27
                      KB; the scratch 30 KB larger); the depth-aware blur's kept term inline;
                      GL's depth-aware blur reads the depth 4 pixels a texel, tests taps only
                      where the depths spread
     0.14 2026-12-21  rows with nothing to shade skipped whole (blur, composite, ambient);
                      the fused call's ambient one sweep; a cheaper depth-aware kept test
     0.13 2026-12-21  GL: RAW_AMBIENT 4 pixels a texel, the 8-bit ambient 4 pixels a fragment
                      from a depth window; the blur's direction and the composite's case
                      compiled in; CPU ambient: a run of one depth casts nothing
     0.12 2026-12-21  the blur's borders in the kernel, a row's taps two a madd; GL's blur
                      maps 4 pixels a texel (BLUR_TMP, AMBIENT); composite in place
     0.11 2026-12-15  ambs_image (calls of <= 7 args); kernels as code; a block a pass;
                      an interleave origin per layer; the blur told the layer table
     0.10 2026-12-15  LOW..ULTRA halo-free (their bytes change); vector depth-aware blur
     0.9  2026-12-15  layer tables; plans checked whole; sigma 0 a copy; GL hardening
     0.8  2026-12-13  AVX-512BW kernels; strips for the edge columns; vector float ambient
     0.7  2026-12-13  quality levels, sample sets (N taps weigh 16/N), converged reference
     0.6  2026-12-13  one SIMD op layer (SSE2, AVX2, NEON, WASM); ambs_shade in bands
     0.5  2026-12-13  GL calls take description structs; one ambs_sprite; blend over
     0.4  2026-12-13  layer_spacing (the seed's look for any spacing); strength 0 refused
     0.3  2026-12-12  fast 8-bit ambient and blur (SSE2), the same bytes
     0.2  2026-12-12  GL path: embedded GLSL, GL helpers
     0.1  2026-12-12  CPU reference pipeline

   LICENSE: MIT, see end of file.
*/
#ifndef AMBSHADOW_H
#define AMBSHADOW_H

#include <stddef.h>

#ifndef AMBSHADOW_DEF
#ifdef AMBSHADOW_STATIC
#if defined(__GNUC__) || defined(__clang__)
#define AMBSHADOW_DEF static __attribute__((unused))
#else
#define AMBSHADOW_DEF static
#endif
#else
#define AMBSHADOW_DEF extern
#endif
#endif

#ifndef AMBSHADOW_MAX_DIMENSION
#define AMBSHADOW_MAX_DIMENSION (1 << 15)
#endif

#define AMBS_MAX_SAMPLES 64
#define AMBS_SEED_SAMPLE_COUNT 16
#define AMBS_MAX_BLUR_RADIUS 64
#define AMBS_MAX_SHIFT 65536.0f
#define AMBS_SEED_LAYER_SPACING 4 /* levels between the seed's tightly packed layers */
#define AMBS_MAX_LAYERS 64        /* entries of a layer table: 4 (64 - 1) <= 255 */

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ambs_result {
    AMBS_OK = 0,
    AMBS_ERR_NULL_POINTER,
    AMBS_ERR_BAD_SIZE,
    AMBS_ERR_BAD_STRIDE,
    AMBS_ERR_TOO_LARGE,
    AMBS_ERR_MISALIGNED,
    AMBS_ERR_BAD_ROWS,
    AMBS_ERR_OVERLAP,
    AMBS_ERR_NOT_FINITE,
    AMBS_ERR_BAD_SAMPLE_COUNT,
    AMBS_ERR_BAD_SAMPLES,
    AMBS_ERR_BAD_SPREAD,
    AMBS_ERR_BAD_OFFSET,
    AMBS_ERR_BAD_THRESHOLD,
    AMBS_ERR_BAD_CUTOFF,
    AMBS_ERR_BAD_SIGMA,
    AMBS_ERR_BAD_TOLERANCE,
    AMBS_ERR_BAD_STRENGTH,
    AMBS_ERR_BAD_LAYER_SPACING,
    AMBS_ERR_BAD_SPRITE,
    AMBS_ERR_BAD_ARGUMENT,
    AMBS_ERR_OUT_OF_MEMORY,
    AMBS_ERR_SCRATCH_TOO_SMALL,
    AMBS_ERR_GL_LOAD,
    AMBS_ERR_GL_COMPILE,
    AMBS_ERR_GL_LINK,
    AMBS_ERR_GL_FRAMEBUFFER,
    AMBS_ERR_GL_NOT_SIZED,
    AMBS_ERR_GL_BAD_NAME,
    AMBS_ERR_BAD_PLAN,
    AMBS_ERR_HALF_RESOLUTION,
    AMBS_ERR_BAD_LAYERS,
    AMBS_RESULT_COUNT
} ambs_result;

/* A readable sentence for a result code (never NULL). */
AMBSHADOW_DEF const char *ambs_result_string(ambs_result r);

/* An image: what every CPU pass takes for each picture it reads or
   writes. A call reads its input images and writes only the ones it names
   as outputs (out, dst, tmp, ...); the images of one call have one size
   (a half-resolution image AMBS_HALF_SIZE of it), else AMBS_ERR_BAD_SIZE.
   Pixels by pass: depth, ambient and maps 1 byte; colour RGBA8, 4 bytes;
   the float path's depth and ambient 1 float. */
typedef struct ambs_image {
    void *pixels;      /* row 0 (the top) first; NULL: none (where a call allows it) */
    int width, height; /* in pixels, 1..AMBSHADOW_MAX_DIMENSION */
    int stride;        /* bytes from one row to the next; 0: packed (width pixels) */
} ambs_image;

/* {pixels, width, height, stride}: an image of your pixels, read-only ones
   too (a call writes only its output images). It reads none of them: GCC
   is told so, or it would take an output buffer not yet written for one
   read uninitialised. */
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 11
#define AMBS__READS_NONE(n) __attribute__((access(none, n)))
#else
#define AMBS__READS_NONE(n)
#endif
AMBS__READS_NONE(1)
AMBSHADOW_DEF ambs_image ambs_image_make(const void *pixels, int width, int height, int stride);

/* Which vector kernels the CPU calls take in this build on this CPU:
   "avx512bw", "avx2", "sse2", "neon", "wasm-simd128" or "scalar", with
   " (run-time dispatch)" after it where the build asks the CPU (section 5). */
AMBSHADOW_DEF const char *ambs_cpu_path(void);

/* The seed shader's 16 Poisson disc points: 2 * AMBS_SEED_SAMPLE_COUNT
   floats, (x, y) pairs, +y down (the seed's y negated). */
AMBSHADOW_DEF const float *ambs_seed_samples(void);
/* The project's sample sets (tools/gen_samples.c prints them): golden-angle
   spirals of 4, 8, 12, 16, 24, 32 or 64 points in the unit disc, each point
   an equal share of its area; 2 * count floats, or NULL for another count.
   Points 4i + k of a set are subset k of interleaved sampling. */
#define AMBS_SAMPLE_SET_COUNTS(X) X(4) X(8) X(12) X(16) X(24) X(32) X(64)
AMBSHADOW_DEF const float *ambs_sample_set(int count);

/* ---- colour + depth pass ----------------------------------------------- */
/* One sprite for both paths: the CPU draws rgba, the GL path texture.
   width, height (and stride) are the image's; src_* pick the cell of a
   sprite sheet, flip mirrors it. */
typedef struct ambs_sprite {
    const unsigned char *rgba; /* CPU: straight-alpha RGBA8 pixels        */
    unsigned int texture;      /* GL: an RGBA8 texture, row 0 = the
                                  sprite's TOP (as glTexImage2D of an
                                  image file's rows), complete            */
    int width, height, stride; /* size in pixels; stride in bytes (CPU),
                                  0 = width * 4                           */
    int x, y;                  /* top-left on screen, pixels, +y down;
                                  may be off screen                       */
    unsigned char depth;       /* layer depth level, 255 = nearest        */
    int src_x, src_y;          /* the part of the image drawn (a sprite
                                  sheet's cell), top-left in it, +y down  */
    int src_width, src_height; /* its size, drawn at (x, y); 0 = the
                                  image's width (height), each on its own */
    int flip;                  /* AMBS_FLIP_X | AMBS_FLIP_Y: mirrored     */
} ambs_sprite;
#define AMBS_FLIP_X 1 /* left-right */
#define AMBS_FLIP_Y 2 /* upside down */

/* Draws sprites[0..count-1] in order (back to front) into colour (RGBA8)
   and depth (8-bit); either image may be without pixels ({0}) to skip that
   target (not both: AMBS_ERR_NULL_POINTER); the caller clears them. Scalar
   only: it is its own reference. */
AMBSHADOW_DEF ambs_result ambs_draw_sprites(
    const ambs_sprite *sprites, int count, ambs_image colour, ambs_image depth);

/* ---- ambient pass ---------------------------------------------------- */
typedef struct ambs_ambient_params {   /* defaults: ambs_ambient_default() */
    int          sample_count; /* 16: 1..AMBS_MAX_SAMPLES (1..16 from the
                                  seed table)                             */
    const float *samples;      /* NULL = the seed table; else sample_count
                                  (x, y) pairs in [-1, 1], +y down        */
    float spread_x, spread_y;  /* 5.6, 4.2: disc radius in pixels, >= 0;
                                  pixels of YOUR map: the same look at
                                  another size wants other values, and
                                  ambs_ambient_seed_shader(W, H) gives the
                                  seed's screen-relative geometry for any
                                  W x H (spread 0.007 W, 0.007 H)         */
    float offset_x, offset_y;  /* 0.8, -1.8: drop offset in pixels, +y down
                                  (seed shader: 0.001 W, -0.003 H)        */
    float threshold;           /* 0.01: depth units, [0, 1): a caster must
                                  be nearer by more than this ...         */
    float cutoff;              /* 0.08: ... and by less than this, (t, 1] */
    int   layer_spacing;       /* 4: levels between adjacent layers of YOUR
                                  depth map, 1..255 (0 = 4); threshold and
                                  cutoff act on your gaps scaled by
                                  4 / layer_spacing (sections 3 and 8)    */
    int   interleave;          /* 0: off; 1: the pixels of each 2x2 tile
                                  take 4 different subsets of sample_count
                                  taps: samples holds 4 * sample_count
                                  points, point 4i + k being tap i of
                                  subset k; the blur removes the pattern  */
    int   half_resolution;     /* 0: off; 1: the plan is for the half-size
                                  map of ambs_downsample_u8 (spread and
                                  offset halved); ambs_upsample_u8 brings
                                  its ambient back to full size           */
    const unsigned char *layers; /* NULL: layers evenly spaced, by
                                  layer_spacing. Else YOUR layers' depth
                                  levels, back to front, strictly
                                  increasing, layer_count of them: a gap
                                  counts in layers, as if layer i were at
                                  4 i (section 3); layer_spacing must then
                                  be 0 or 4                               */
    int   layer_count;         /* 0; with layers 1..AMBS_MAX_LAYERS        */
} ambs_ambient_params;

/* The depth levels a map holds, back to front: levels[0..*count-1],
   strictly increasing (256 at most). For a map of layers that is the layer
   table (ambs_ambient_params.layers, up to AMBS_MAX_LAYERS of them); where
   the levels are evenly spaced *spacing is their gap (the layer_spacing
   that fits), else 0. spacing may be NULL. */
AMBSHADOW_DEF ambs_result ambs_depth_layers(
    ambs_image depth, unsigned char levels[256], int *count, int *spacing);

/* The seed's values at the seed's own 800x600 screen: 16 seed samples,
   spread (5.6, 4.2) px, offset (0.8, -1.8) px, threshold 0.01, cutoff 0.08,
   layer spacing 4 levels (a caster 1 to 5 layers nearer casts, darkest at
   1 layer). */
AMBSHADOW_DEF ambs_ambient_params ambs_ambient_default(void);
/* The seed shader's exact UV geometry converted for a width x height screen:
   spread (0.007 W, 0.007 H), offset (0.001 W, -0.003 H). */
AMBSHADOW_DEF ambs_ambient_params ambs_ambient_seed_shader(int width, int height);

/* Everything the per-frame ambient calls need, decided once. */
typedef struct ambs_ambient_plan {
    int   count;                /* taps a pixel, N                        */
    int   dx[AMBS_MAX_SAMPLES], dy[AMBS_MAX_SAMPLES]; /* integer offsets;
                                   interleaved: subset k's at k*N..k*N+N-1 */
    int   interleave;           /* 0 or 1 (4 subsets)                     */
    int   pattern_x, pattern_y; /* interleaved: pixel (x, y) takes subset
                                   ((x + pattern_x) & 1) + 2 ((y + pattern_y)
                                   & 1). YOURS to set each frame (0 after
                                   init): your camera's scroll in pixels,
                                   so the pattern stays on the world      */
    int   layer_pattern_x[AMBS_MAX_LAYERS], layer_pattern_y[AMBS_MAX_LAYERS];
                                /* with a layer table: a pixel of layer i
                                   (the listed depth nearest its own; a
                                   tie, the nearer the viewer) adds these
                                   to pattern_x, pattern_y. YOURS to set
                                   each frame (0 after init): layer i's
                                   own scroll less the camera's, so the
                                   pattern stays on every layer of a
                                   parallax (no crawl). Nonzero without a
                                   table: AMBS_ERR_BAD_PLAN               */
    int   half_resolution;      /* 0 or 1                                 */
    int   level_min, level_max; /* 8-bit: L contributes iff in this range */
    int   cutoff_q;             /* cutoff * 255 in 1/256 levels           */
    int   layer_spacing;        /* S, 1..255                              */
    float threshold, cutoff;    /* float path                             */
    float depth_scale;          /* float path: 4 / S                      */
    float tap_weight;           /* float path: 16 / N                     */
    int   layer_count;          /* 0, or the layer table's entries (S = 4) */
    unsigned char layers[AMBS_MAX_LAYERS]; /* the table; 0 past count     */
    unsigned char level_of[256]; /* depth level -> the level the passes
                                   compare: d itself without a table; with
                                   one, layer i's depth -> 4 i, between
                                   two layers rounded linearly (half up),
                                   below the first 0, above the last
                                   4 (count - 1)                          */
} ambs_ambient_plan;

AMBSHADOW_DEF ambs_result ambs_ambient_plan_init(ambs_ambient_plan *plan,
                                                 const ambs_ambient_params *params);

/* Raw ambient from 8-bit depth. out must not overlap depth. The fast path:
   unclamped interior loops and the vector kernels of this build and CPU
   (ambs_cpu_path). */
AMBSHADOW_DEF ambs_result ambs_ambient_u8(const ambs_ambient_plan *plan, ambs_image depth, ambs_image out);
AMBSHADOW_DEF ambs_result ambs_ambient_u8_rows(
    const ambs_ambient_plan *plan, ambs_image depth, ambs_image out, int y0, int y1);
/* The scalar reference the fast path must match byte for byte: section 8
   transcribed pixel by pixel. Slow; for tests and for doubt. */
AMBSHADOW_DEF ambs_result ambs_ambient_u8_reference(const ambs_ambient_plan *plan, ambs_image depth, ambs_image out);
AMBSHADOW_DEF ambs_result ambs_ambient_u8_reference_rows(
    const ambs_ambient_plan *plan, ambs_image depth, ambs_image out, int y0, int y1);

/* Half resolution: half is ceil(W/2) x ceil(H/2), half(i, j) =
   depth(2i, 2j). ambs_upsample_u8 gives full-size pixel (x, y) the
   half-size ambient of the candidate, of its 2x2 nearest half-size
   pixels, whose depth is nearest its own (section 8). */
#define AMBS_HALF_SIZE(n) (((n) + 1) / 2)
AMBSHADOW_DEF ambs_result ambs_downsample_u8(ambs_image depth, ambs_image half);
AMBSHADOW_DEF ambs_result ambs_upsample_u8(ambs_image half_ambient, ambs_image depth, ambs_image out);
AMBSHADOW_DEF ambs_result ambs_upsample_u8_rows(
    ambs_image half_ambient, ambs_image depth, ambs_image out, int y0, int y1);

/* The converged ambient: what the estimator gives with infinitely many
   sample points spread uniformly over the disc (section 8), in levels
   0..255 as floats, of params' geometry, threshold, cutoff and spacing
   or layer table (the sample set, interleave and half_resolution are
   ignored: this is what they all approximate). For measuring error; slow,
   and the one CPU call that allocates (its table of disc shares; spread
   at most 256 px). */
AMBSHADOW_DEF ambs_result ambs_ambient_converged(
    const ambs_ambient_params *params, ambs_image depth, ambs_image out);

/* Raw ambient in [0, 1] from float depth (strides in bytes, multiples of 4;
   pixels aligned to a float).
   The fast path: unclamped interior loops and the vector kernels. */
AMBSHADOW_DEF ambs_result ambs_ambient_f32(const ambs_ambient_plan *plan, ambs_image depth, ambs_image out);
AMBSHADOW_DEF ambs_result ambs_ambient_f32_rows(
    const ambs_ambient_plan *plan, ambs_image depth, ambs_image out, int y0, int y1);
/* The scalar transcription of section 8's float expressions, pixel by
   pixel with clamped taps: what the fast path must give (the same floats
   where the compiler does not fuse multiply-adds). */
AMBSHADOW_DEF ambs_result ambs_ambient_f32_reference(const ambs_ambient_plan *plan, ambs_image depth, ambs_image out);
AMBSHADOW_DEF ambs_result ambs_ambient_f32_reference_rows(
    const ambs_ambient_plan *plan, ambs_image depth, ambs_image out, int y0, int y1);

/* ---- blur -------------------------------------------------------------- */
/* The blur's weights. */
typedef enum ambs_blur_shape {
    AMBS_BLUR_GAUSSIAN = 0, /* exp(-k^2 / 2 sigma^2), radius ceil(3 sigma)  */
    AMBS_BLUR_BOX           /* equal weights, radius r of the same variance
                               (r (r + 1) / 3 = sigma^2, rounded): about
                               half the taps                              */
} ambs_blur_shape;

typedef struct ambs_blur_params { /* defaults: ambs_blur_default() */
    float sigma;           /* 2: Gaussian sigma in pixels, 0..21.33;
                              0 = copy                                     */
    ambs_blur_shape shape; /* AMBS_BLUR_GAUSSIAN                          */
    int   depth_aware;     /* 0: nonzero drops taps across a depth edge   */
    float depth_tolerance; /* 0.01: depth units, [0, 1]: same surface iff
                              |diff| <= this                               */
    const unsigned char *layers; /* NULL; else the ambient's layer table
                              (layer_count depths, as there): the tolerance
                              then stays below its smallest gap, so that
                              every listed layer is a surface of its own,
                              as layers 4 apart are at the default        */
    int   layer_count;     /* 0; with layers 1..AMBS_MAX_LAYERS            */
} ambs_blur_params;

/* sigma 2 px, plain blur, depth_tolerance 0.01 (the default threshold:
   pixels that cannot shadow each other count as one surface). */
AMBSHADOW_DEF ambs_blur_params ambs_blur_default(void);

typedef struct ambs_blur_plan {
    int radius;                              /* R = ceil(3 sigma), <= 64    */
    int weight[2 * AMBS_MAX_BLUR_RADIUS + 1];/* q_{-R..R}, sum 65536        */
    int depth_aware;
    int tolerance_levels;
} ambs_blur_plan;

AMBSHADOW_DEF ambs_result ambs_blur_plan_init(ambs_blur_plan *plan,
                                              const ambs_blur_params *params);

/* Both passes. depth is read only for a depth-aware plan (else may be NULL);
   tmp holds the horizontal pass (W x H bytes; a plan of sigma 0, the
   identity, copies src to dst and leaves tmp as it was, where GL's
   BLUR_TMP holds the raw ambient); dst may not overlap src or tmp, tmp
   may not overlap src. */
AMBSHADOW_DEF ambs_result ambs_blur_u8(
    const ambs_blur_plan *plan, ambs_image src, ambs_image depth, ambs_image tmp, ambs_image dst);
/* The scalar reference of ambs_blur_u8 (section 8 transcribed tap by tap,
   every tap clamped); ambs_blur_u8 must give its bytes. Slow; for tests. */
AMBSHADOW_DEF ambs_result ambs_blur_u8_reference(
    const ambs_blur_plan *plan, ambs_image src, ambs_image depth, ambs_image tmp, ambs_image dst);
/* One pass over rows y0..y1-1: _h reads rows y0..y1-1 of src, _v reads src
   rows y0-R..y1-1+R (clamped), so run _h over the whole image first. */
AMBSHADOW_DEF ambs_result ambs_blur_u8_h_rows(
    const ambs_blur_plan *plan, ambs_image src, ambs_image depth, ambs_image dst, int y0, int y1);
AMBSHADOW_DEF ambs_result ambs_blur_u8_v_rows(
    const ambs_blur_plan *plan, ambs_image src, ambs_image depth, ambs_image dst, int y0, int y1);
/* Both passes without rounding (clamp to edge): each pixel the sum of its
   taps weighted q_k, over the weights' sum (65536; depth-aware, over the
   kept taps: depth within tolerance_levels of the pixel's own, as
   ambs_blur_u8), in double, then to float: the blur of a float reference,
   e.g. of ambs_ambient_converged's, that a level's 8-bit map is measured
   against. depth (8-bit) as ambs_blur_u8's; src, tmp, dst float, none
   overlapping another, nor tmp or dst the depth. Strides in bytes. */
AMBSHADOW_DEF ambs_result ambs_blur_f32(
    const ambs_blur_plan *plan, ambs_image src, ambs_image depth, ambs_image tmp, ambs_image dst);

/* ---- quality levels -------------------------------------------------- */
/* Named settings, chosen from docs/bench.md's measured speed against
   error (README, "Quality levels": which to pick when). SEED is the seed's own 16 points:
   exactly the defaults. LOW..ULTRA blur depth-aware: no halo (a shadow
   never bleeds onto its own caster, nor onto a layer nothing is nearer
   than) where layers lie more than the blur's tolerance apart (section
   3). */
/*  X(NAME, name, taps a pixel, sample set (0: the seed's), interleave,
      half_resolution, blur shape, depth-aware blur, what it is)           */
#define AMBS_QUALITIES(X)                                                                  \
    X(SEED, "seed", 16, 0, 0, 0, AMBS_BLUR_GAUSSIAN, 0, "the seed's 16 Poisson points (the defaults)") \
    X(LOW, "low", 4, 16, 1, 0, AMBS_BLUR_BOX, 1, "4 taps a pixel, 4 subsets of the 16-point spiral, box blur, no halo") \
    X(MEDIUM, "medium", 4, 16, 1, 0, AMBS_BLUR_GAUSSIAN, 1, "4 taps a pixel, 4 subsets of the 16-point spiral, no halo") \
    X(HIGH, "high", 8, 32, 1, 0, AMBS_BLUR_GAUSSIAN, 1, "8 taps a pixel, 4 subsets of the 32-point spiral, no halo") \
    X(ULTRA, "ultra", 16, 64, 1, 0, AMBS_BLUR_GAUSSIAN, 1, "16 taps a pixel, 4 subsets of the 64-point spiral, no halo")
#define AMBS__QUALITY_ENUM(NAME, name, taps, set, il, half, shape, aware, what) AMBS_QUALITY_##NAME,
typedef enum ambs_quality { AMBS_QUALITIES(AMBS__QUALITY_ENUM) AMBS_QUALITY_COUNT } ambs_quality;
#undef AMBS__QUALITY_ENUM

/* Sets the sample set, interleave, resolution, blur shape and depth-aware
   flag of level q in the params you have filled (geometry, threshold,
   cutoff, spacing, sigma, depth_tolerance untouched); either pointer may
   be NULL. AMBS_ERR_BAD_ARGUMENT for an
   unknown q. */
AMBSHADOW_DEF ambs_result ambs_quality_apply(ambs_quality q, ambs_ambient_params *ambient,
                                             ambs_blur_params *blur);
/* "seed", "low", ... and a line on what it is; NULL for an unknown q. */
AMBSHADOW_DEF const char *ambs_quality_name(ambs_quality q);
AMBSHADOW_DEF const char *ambs_quality_description(ambs_quality q);

/* ---- error against a reference ------------------------------------------- */
/* An 8-bit map against a float reference (levels 0..255). A NaN anywhere
   in the reference makes max, means and PSNR NaN (never "equal"). */
typedef struct ambs_error {
    double max_abs;         /* largest |map - ref|                        */
    double mean_abs;        /* over the frame                             */
    double psnr_db;         /* 10 log10(255^2 / mean square); 999 if equal */
    double shaded_mean_abs; /* over the pixels below 255 in either map    */
    long   shaded_pixels;
} ambs_error;
AMBSHADOW_DEF ambs_result ambs_measure_error(ambs_image map, ambs_image ref, ambs_error *out);

/* ---- composite --------------------------------------------------------- */
/* How the composite meets what is already in its output. */
typedef enum ambs_blend {
    AMBS_BLEND_REPLACE = 0, /* out = the shaded colour, alpha kept            */
    AMBS_BLEND_OVER         /* the shaded colour "over" what out holds, by the
                               colour's alpha A, as premultiplied colour
                               (section 8): the caller's own background
                               survives where the colour is clear        */
} ambs_blend;

typedef struct ambs_composite_params { /* defaults: ambs_composite_default() */
    float         strength; /* 1: how much of the shade, (0, 1]           */
    unsigned char tint[3];  /* 0, 0, 0: the colour of full shadow         */
    ambs_blend    blend;    /* AMBS_BLEND_REPLACE: the composite is the
                               frame (ambs_shade's whole output, the CPU
                               and GL alike); a game that draws its own
                               background into the window first sets
                               AMBS_BLEND_OVER, or the library's clear
                               colour shows where no sprite is          */
} ambs_composite_params;

AMBSHADOW_DEF ambs_composite_params ambs_composite_default(void);

/* out = colour x ambient (RGBA8; out may be the colour buffer itself). */
AMBSHADOW_DEF ambs_result ambs_composite(
    const ambs_composite_params *params, ambs_image rgba, ambs_image ambient, ambs_image out);
AMBSHADOW_DEF ambs_result ambs_composite_rows(
    const ambs_composite_params *params, ambs_image rgba, ambs_image ambient, ambs_image out, int y0, int y1);
/* The same by section 8's scalar expressions alone, no kernel: what the
   fast path must match byte for byte. */
AMBSHADOW_DEF ambs_result ambs_composite_reference(
    const ambs_composite_params *params, ambs_image rgba, ambs_image ambient, ambs_image out);
AMBSHADOW_DEF ambs_result ambs_composite_reference_rows(
    const ambs_composite_params *params, ambs_image rgba, ambs_image ambient, ambs_image out, int y0, int y1);

/* ---- the whole pipeline in one call -------------------------------------- */
/* Ambient, blur and composite in bands of rows with the halo each pass
   needs, so a band stays in cache: the bytes of the three calls one by one.
   Zero means default in every field but the images. */
typedef struct ambs_shade_desc {
    const unsigned char *depth;   /* width x height levels, 255 = nearest    */
    int depth_stride;             /* bytes; 0 = width                        */
    const unsigned char *colour;  /* RGBA8, straight alpha                   */
    int colour_stride;            /* bytes; 0 = width * 4                    */
    unsigned char *out;           /* RGBA8; may be colour itself             */
    int out_stride;               /* bytes; 0 = width * 4                    */
    int width, height;
    const ambs_ambient_plan     *ambient;   /* NULL = ambs_ambient_default() */
    const ambs_blur_plan        *blur;      /* NULL = ambs_blur_default()    */
    const ambs_composite_params *composite; /* NULL = ambs_composite_default() */
    void  *scratch;               /* caller-owned, scratch_size bytes, not
                                     overlapping the images: at least
                                     ambs_shade_scratch_size(blur, width,
                                     band_rows)                              */
    size_t scratch_size;
    int    band_rows;             /* rows a band, 0 = 64                     */
} ambs_shade_desc;

/* Bytes of scratch ambs_shade needs (blur NULL: the default blur). */
AMBSHADOW_DEF size_t ambs_shade_scratch_size(const ambs_blur_plan *blur, int width, int band_rows);
AMBSHADOW_DEF ambs_result ambs_shade(const ambs_shade_desc *desc);
/* Rows y0..y1-1 only (a job system's split; each job its own scratch). */
AMBSHADOW_DEF ambs_result ambs_shade_rows(const ambs_shade_desc *desc, int y0, int y1);

/* ---- GL helpers (section 4) ---------------------------------------------- */
#ifndef AMBSHADOW_NO_GL

/* What glfwGetProcAddress and eglGetProcAddress are (wrap SDL's). */
typedef void (*ambs_gl_proc)(void);
typedef ambs_gl_proc (*ambs_gl_loader)(const char *name);

typedef struct ambs_gl ambs_gl; /* opaque: programs, textures, FBOs */

typedef struct ambs_gl_desc {
    ambs_gl_loader get_proc_address; /* required unless AMBSHADOW_GL_DIRECT */
    const char    *glsl_version;     /* NULL: "#version 330 core", or
                                        "#version 300 es" on a GLES context;
                                        below 64 characters */
    int caller_resets_state;         /* 0: every helper restores the GL state
                                        it touches (section 4); nonzero: it
                                        does not, and you reset what you rely
                                        on after our calls (sokol_gfx's
                                        contract): ~40 glGet calls fewer a
                                        call                                */
} ambs_gl_desc;

/* The context's screen-sized textures (GL convention: row 0 = bottom). */
typedef enum ambs_gl_texture_id {
    AMBS_GL_COLOUR = 0,  /* RGBA8: the colour pass                      */
    AMBS_GL_DEPTH,       /* R8: the depth pass                          */
    AMBS_GL_DEPTH_F32,   /* R32F: float depth, filled by ambs_gl_upload */
    AMBS_GL_RAW_AMBIENT, /* the ambient pass,                           */
    AMBS_GL_BLUR_TMP,    /* the horizontal blur pass, and               */
    AMBS_GL_AMBIENT,     /* the blurred ambient: one byte a pixel held 4
                            pixels a texel (RGBA8, (W + 3) / 4 texels a
                            row: pixels 4i..4i+3 in texel i's R, G, B, A;
                            the last texel's padding undefined), so that
                            a fetch brings 4; ambs_gl_upload and
                            ambs_gl_read take and give one byte a pixel */
    AMBS_GL_HALF_AMBIENT,/* R8, AMBS_HALF_SIZE(W) x AMBS_HALF_SIZE(H): a
                            half-resolution plan's ambient, before the
                            upsample into RAW_AMBIENT                   */
    AMBS_GL_TEXTURE_COUNT
} ambs_gl_texture_id;

/* Where a pass draws: a rectangle of a framebuffer, in the library's
   coordinates (top-left origin, +y down, like everything else). Zero means
   default throughout: the window's framebuffer, of the context's size,
   all of it. */
typedef struct ambs_gl_target {
    unsigned int framebuffer; /* 0 = the default framebuffer (the window;
                                 a surfaceless EGL context has none: an
                                 FBO of yours, or AMBS_ERR_GL_FRAMEBUFFER) */
    int fb_width, fb_height;  /* that framebuffer's size; 0 = the context's
                                 (pass the window's, e.g. from
                                 glfwGetFramebufferSize)                 */
    int x, y;                 /* the rectangle's top-left in it           */
    int width, height;        /* its size; 0 = the rest of the framebuffer */
} ambs_gl_target;

/* What the passes after the sprites read and where the composite goes.
   Zero means default throughout: the seed's ambient plan, the default
   blur, the default composite, the context's own textures, the window. */
typedef struct ambs_gl_passes {
    const ambs_ambient_plan     *ambient;   /* NULL = ambs_ambient_default() */
    const ambs_blur_plan        *blur;      /* NULL = ambs_blur_default()    */
    const ambs_composite_params *composite; /* NULL = ambs_composite_default() */
    unsigned int depth_texture;  /* 0 = the context's DEPTH (DEPTH_F32 when
                                    depth_is_float); else the caller's R8
                                    (or float) texture of the context's size;
                                    a depth-aware blur reads 8-bit DEPTH
                                    where it is float (ambs_gl_blur) */
    int          depth_is_float; /* 1: the ambient reads float depth; 0/1 */
    unsigned int colour_texture; /* 0 = the context's COLOUR; else the
                                    caller's RGBA texture of its size      */
    ambs_gl_target target;       /* where the composite draws             */
} ambs_gl_passes;

/* The embedded GLSL. */
typedef enum ambs_gl_shader_id {
    AMBS_GL_VS_FULLSCREEN = 0, AMBS_GL_VS_SPRITE, AMBS_GL_FS_SPRITE_DEPTH,
    AMBS_GL_FS_SPRITE_COLOUR_DEPTH, AMBS_GL_FS_AMBIENT_U8, AMBS_GL_FS_AMBIENT_F32,
    AMBS_GL_FS_BLUR, AMBS_GL_FS_COMPOSITE, AMBS_GL_FS_SHOW, AMBS_GL_FS_UPSAMPLE,
    AMBS_GL_FS_GAME_SPRITE, /* yours to copy: a game's sprite shader (section 4) */
    AMBS_GL_FS_DEPTH_WINDOW, /* the depth 4 pixels a texel, for the ambient and the depth-aware blur */
    AMBS_GL_SHADER_COUNT
} ambs_gl_shader_id;

/* The whole source of one shader for a "#version ..." line: writes at most
   size bytes (NUL included) and returns the full length, or -1 for a bad
   id. Needs no GL context (glslangValidator checks run on it). */
AMBSHADOW_DEF int ambs_gl_shader_text(ambs_gl_shader_id id, const char *version_line,
                                      char *buf, int size);

/* Compiles and links every program in the current GL context. On failure
   returns the code, *out = NULL, and (if log) the shader's #version line and
   compile log in log[0..log_size-1]. */
AMBSHADOW_DEF ambs_result ambs_gl_create(ambs_gl **out, const ambs_gl_desc *desc,
                                         char *log, int log_size);
/* Deletes everything the context made, in its GL context (current). Like
   free(): NULL is harmless, a second call on the same pointer is not. */
AMBSHADOW_DEF void ambs_gl_destroy(ambs_gl *gl);
/* Programs are made for a plan's structure (taps a pixel, interleave, half
   resolution, a layer table; a blur's radius and depth-awareness); its
   values (spread, offset, threshold, cutoff, sigma's weights, strength,
   tint, the pattern) are uniforms, so a plan whose values change every
   frame compiles nothing. ambs_gl_create compiles the named levels'
   structures (at the default sigma); the first frame of any other
   structure compiles its programs then, unless prepared here first.
   Where a driver finishes a program's code at its first draw (llvmpipe
   does), ambs_gl_resize draws the named levels' passes once (its own
   doc); a prepared plan's first frame pays that.
   Preparing also compiles this plan's values in: a plan that stays as it
   is runs fastest prepared (docs/bench.md measures how much). Where the
   driver refuses such a program (AMBS_ERR_GL_COMPILE here), the general
   program serves with the same bytes, and the refused one is remembered
   among the 16 structures the context keeps (the least recently used
   goes first): not compiled again, here or in a frame, while it is. */
AMBSHADOW_DEF ambs_result ambs_gl_prepare(ambs_gl *gl, const ambs_gl_passes *passes);
/* (Re)creates the screen-sized textures and FBOs (what they held is
   gone), then draws the named levels' ambient and blur passes over the
   new maps' first texel (4 pixels), with the programs the context holds
   for them (it compiles nothing here; SEED's makes the depth window, 4
   bytes a pixel): a driver that finishes a program's code at its first
   draw (llvmpipe) does it then, not in a level's first frame. On any
   error (a size above GL_MAX_TEXTURE_SIZE, no memory, an incomplete
   framebuffer) the context keeps the ones it had, untouched, and draws
   nothing. */
AMBSHADOW_DEF ambs_result ambs_gl_resize(ambs_gl *gl, int width, int height);
AMBSHADOW_DEF unsigned int ambs_gl_texture(const ambs_gl *gl, ambs_gl_texture_id id);

/* CPU <-> GL copies of the context's textures, in the CPU convention (row
   0 = top; the helpers flip). DEPTH_F32 takes floats, COLOUR RGBA8, the
   rest one byte a pixel. One GL transfer each; a read waits for the GPU. */
AMBSHADOW_DEF ambs_result ambs_gl_upload(ambs_gl *gl, ambs_gl_texture_id id,
                                         const void *pixels, int stride);
AMBSHADOW_DEF ambs_result ambs_gl_read(ambs_gl *gl, ambs_gl_texture_id id,
                                       void *pixels, int stride);
/* An RGBA8 sprite texture from CPU pixels (row 0 = top); delete it with
   glDeleteTextures or ambs_gl_delete_texture. */
AMBSHADOW_DEF ambs_result ambs_gl_texture_from_rgba(ambs_gl *gl, ambs_image rgba, unsigned int *texture);
AMBSHADOW_DEF void ambs_gl_delete_texture(ambs_gl *gl, unsigned int texture);

/* The framebuffer that renders into one of the context's textures (0 for
   DEPTH_F32): bind COLOUR's to draw your own background and sprites with
   your own GL (one colour attachment, location 0), DEPTH's to write depth
   levels (red = level / 255) for your own drawing. Restore your state. */
AMBSHADOW_DEF unsigned int ambs_gl_framebuffer(const ambs_gl *gl, ambs_gl_texture_id id);
/* The framebuffer of the sprite pass: COLOUR at location 0 and DEPTH at
   location 1, so that your own sprite shader (atlases, transforms) writes
   both in one draw, as ambs_gl_draw_sprites does: the lines it needs are
   AMBS_GL_FS_GAME_SPRITE, the blending is section 4's. 0 before resize. */
AMBSHADOW_DEF unsigned int ambs_gl_sprite_framebuffer(const ambs_gl *gl);

/* The passes, in pipeline order. Each saves and restores the GL state it
   touches. */
AMBSHADOW_DEF ambs_result ambs_gl_clear(ambs_gl *gl, const unsigned char rgba[4],
                                        unsigned char depth);
/* with_colour: "over" into COLOUR too (one draw, two targets); else depth
   only. Each sprite's texture must be a name GL knows. */
AMBSHADOW_DEF ambs_result ambs_gl_draw_sprites(ambs_gl *gl, const ambs_sprite *sprites,
                                               int count, int with_colour);
/* depth -> RAW_AMBIENT with passes->ambient (NULL passes: all defaults);
   a half-resolution plan (8-bit depth only) draws HALF_AMBIENT and
   upsamples it into RAW_AMBIENT, the CPU's three calls in one. */
AMBSHADOW_DEF ambs_result ambs_gl_ambient(ambs_gl *gl, const ambs_gl_passes *passes);
/* RAW_AMBIENT -> BLUR_TMP -> AMBIENT with passes->blur; a depth-aware plan
   reads 8-bit depth levels: passes->depth_texture, or with depth_is_float
   the context's DEPTH (upload the levels there too). */
AMBSHADOW_DEF ambs_result ambs_gl_blur(ambs_gl *gl, const ambs_gl_passes *passes);
/* colour x AMBIENT into passes->target, nearest-scaled to its rectangle;
   passes->composite->blend says whether it replaces what is there or goes
   over it (GL blending: within 1 level of the CPU's "over"). */
AMBSHADOW_DEF ambs_result ambs_gl_composite(ambs_gl *gl, const ambs_gl_passes *passes);
/* The three in one call. All input is checked first, so on an error
   nothing is drawn. */
AMBSHADOW_DEF ambs_result ambs_gl_run_passes(ambs_gl *gl, const ambs_gl_passes *passes);
/* Draws one of the context's textures as it is (one-channel maps as grey,
   alpha 1) into target (NULL: the window, the context's size), like the
   composite: for looking at a stage. Not for DEPTH_F32. */
AMBSHADOW_DEF ambs_result ambs_gl_show(ambs_gl *gl, ambs_gl_texture_id id,
                                       const ambs_gl_target *target);

#endif /* AMBSHADOW_NO_GL */

#ifdef __cplusplus
}
#endif
#endif /* AMBSHADOW_H */

/* ======================================================================== */
#if defined(AMBSHADOW_IMPLEMENTATION) && (!defined(AMBSHADOW_IMPLEMENTATION_DONE) || defined(AMBS__T))
#ifndef AMBS__T /* (AMBS__T: this header read again for one target's kernels; see the op layer) */
#define AMBSHADOW_IMPLEMENTATION_DONE

#include <math.h>
#include <stdint.h>
#ifndef AMBSHADOW_NO_GL
#include <stdio.h> /* snprintf: a plan's constants into GLSL */
#endif
#include <string.h>

/* The float path rounds each operation on its own (section 8), so that its
   kernels give its reference's floats: clang fuses a * b - c into one
   instruction unless told not to, within this implementation only. (GCC
   does not in ISO C modes; a GNU-mode build for an FMA target may: build
   the implementation with -ffp-contract=off there; wasm has no fused
   instruction to contract into, and no float_control.) */
#if defined(__clang__) && !defined(__wasm__)
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

#if defined(AMBSHADOW_MALLOC) != defined(AMBSHADOW_FREE)
#error "ambshadow.h: define both AMBSHADOW_MALLOC and AMBSHADOW_FREE, or neither"
#endif
#ifndef AMBSHADOW_MALLOC
#include <stdlib.h>
#define AMBSHADOW_MALLOC(sz) malloc(sz)
#define AMBSHADOW_FREE(p) free(p)
#endif
#ifndef AMBSHADOW_ASSERT
#include <assert.h>
#define AMBSHADOW_ASSERT(x) assert(x)
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ==========================================================================
   [0] COMMON: the seed's samples, result strings, input checks
   Inside: ambs_seed_samples, ambs_sample_set, ambs_result_string; the
   image and row checks every pass calls (ambs__check_image, ...) and the
   integer helpers (ambs__div255).
   ========================================================================== */

static const float ambs__seed_samples[2 * AMBS_SEED_SAMPLE_COUNT] = {
     0.007937789f, -0.73124397f,   -0.10177308f,  0.6509396f,
    -0.9906806f,    0.63400936f,   -0.5583586f,   0.3614012f,
     0.7163085f,   -0.22836149f,   -0.65210974f, -0.37117887f,
    -0.12714535f,  -0.112056136f,   0.48898065f,  0.66669613f,
    -0.9744036f,   -0.9155904f,     0.9274436f,   0.9896486f,
     0.9782181f,   -0.90990245f,    0.96427417f,  0.25506377f,
    -0.5021933f,    0.9712455f,     0.3091557f,   0.17652994f,
     0.4665941f,   -0.96454906f,   -0.461774f,   -0.9360856f,
};

AMBSHADOW_DEF const float *ambs_seed_samples(void) { return ambs__seed_samples; }

/* tools/gen_samples.c's output, as it prints it (tests/test_samples.sh). */
static const float ambs__set4[2 * 4] = {
    0.353553385f, 0.0f, -0.451544374f, 0.413651645f, 0.0691161007f, -0.787542343f, 0.569142461f, 0.742345512f,
};
static const float ambs__set8[2 * 8] = {
    0.25f, 0.0f, -0.319290102f, 0.292495877f, 0.0488724671f, -0.55687654f, 0.402444482f, 0.524917543f,
    -0.738535106f, -0.130636469f, 0.699604928f, -0.445031404f, -0.234004155f, 0.870483816f, -0.4462713f, -0.859268248f,
};
static const float ambs__set12[2 * 12] = {
    0.204124153f, 0.0f, -0.260699272f, 0.238821879f, 0.0399041995f, -0.454687804f, 0.328594536f, 0.428593397f,
    -0.60301137f, -0.106664225f, 0.571225047f, -0.363366604f, -0.191063598f, 0.710747063f, -0.364378989f, -0.701589584f,
    0.790556669f, 0.288710028f, -0.822442472f, 0.339492291f, 0.39647162f, -0.847236812f, 0.292982459f, 0.934074223f,
};
static const float ambs__set16[2 * 16] = {
    0.176776692f, 0.0f, -0.225772187f, 0.206825823f, 0.0345580503f, -0.393771172f, 0.28457123f, 0.371172756f,
    -0.522223175f, -0.0923739299f, 0.494695395f, -0.314684719f, -0.165465921f, 0.615525007f, -0.315561473f, -0.60759443f,
    0.684642136f, 0.25003022f, -0.712256074f, 0.29400897f, 0.343354493f, -0.733728647f, 0.253730237f, 0.808932006f,
    -0.764745891f, -0.443185866f, 0.897134006f, -0.197232395f, -0.547506928f, 0.778772235f, -0.126486778f, -0.976089716f,
};
static const float ambs__set24[2 * 24] = {
    0.144337565f, 0.0f, -0.18434222f, 0.16887258f, 0.0282165315f, -0.321512818f, 0.232351422f, 0.303061306f,
    -0.426393449f, -0.0754229948f, 0.403917104f, -0.256938994f, -0.135102361f, 0.502574086f, -0.257654846f, -0.496098757f,
    0.559008002f, 0.204148814f, -0.581554651f, 0.240057305f, 0.280347764f, -0.599086881f, 0.207169876f, 0.660490215f,
    -0.624412417f, -0.361859739f, 0.732506812f, -0.161039576f, -0.447037518f, 0.635864854f, -0.103276014f, -0.796973884f,
    0.634013474f, 0.534347236f, -0.853183389f, 0.0352818109f, 0.622331798f, -0.619303226f, -0.0416364074f, 0.900425673f,
    -0.592150688f, -0.709594429f, 0.938032031f, 0.126210883f, -0.794792652f, 0.552996039f, 0.217183068f, -0.965400517f,
};
static const float ambs__set32[2 * 32] = {
    0.125f, 0.0f, -0.159645051f, 0.146247938f, 0.0244362336f, -0.27843827f, 0.201222241f, 0.262458771f,
    -0.369267553f, -0.0653182343f, 0.349802464f, -0.222515702f, -0.117002077f, 0.435241908f, -0.22313565f, -0.429634124f,
    0.484115124f, 0.176798061f, -0.503641129f, 0.207895726f, 0.2427883f, -0.518824458f, 0.179414377f, 0.572001278f,
    -0.540757f, -0.313379735f, 0.634369552f, -0.139464363f, -0.387145847f, 0.550675154f, -0.0894396529f, -0.690199673f,
    0.549071729f, 0.462758273f, -0.738878489f, 0.0305549446f, 0.538955152f, -0.536332309f, -0.0360581875f, 0.779791534f,
    -0.512817562f, -0.614526808f, 0.812359571f, 0.109301835f, -0.688310623f, 0.478908628f, 0.188086063f, -0.836061358f,
    0.435033262f, 0.759191036f, -0.85044843f, -0.27131623f, 0.826102376f, -0.38168025f, -0.357888192f, 0.855155587f,
    -0.319407344f, -0.888033748f, 0.84990865f, 0.446688145f, -0.944034636f, 0.248844504f, 0.536595821f, -0.834529757f,
};
static const float ambs__set64[2 * 64] = {
    0.0883883461f, 0.0f, -0.112886094f, 0.103412911f, 0.0172790252f, -0.196885586f, 0.142285615f, 0.185586378f,
    -0.261111587f, -0.046186965f, 0.247347698f, -0.157342359f, -0.0827329606f, 0.307762504f, -0.157780737f, -0.303797215f,
    0.342321068f, 0.12501511f, -0.356128037f, 0.147004485f, 0.171677247f, -0.366864324f, 0.126865119f, 0.404466003f,
    -0.382372946f, -0.221592933f, 0.448567003f, -0.0986161977f, -0.273753464f, 0.389386117f, -0.0632433891f, -0.488044858f,
    0.388252378f, 0.327219516f, -0.522466004f, 0.021605609f, 0.381098837f, -0.379244238f, -0.0254969876f, 0.551395893f,
    -0.362616748f, -0.43453607f, 0.574424982f, 0.0772880688f, -0.486709118f, 0.338639528f, 0.132996932f, -0.591184676f,
    0.307614982f, 0.536829114f, -0.601357818f, -0.19184956f, 0.584142625f, -0.269888699f, -0.253065169f, 0.60468632f,
    -0.225855097f, -0.627934694f, 0.600976169f, 0.315856218f, -0.667533278f, 0.175959632f, 0.379430532f, -0.590101659f,
    0.120699093f, 0.702313483f, -0.572007835f, -0.442995012f, 0.73170191f, -0.0606200099f, -0.505760252f, 0.546712041f,
    0.00368402805f, -0.755181372f, 0.514304936f, 0.566946149f, -0.772294879f, -0.071576111f, 0.625787318f, -0.474950254f,
    -0.142380565f, 0.782649517f, -0.42888394f, -0.681539476f, 0.785920143f, 0.215388119f, -0.73348552f, 0.37641266f,
    0.289861679f, -0.781852126f, 0.317911476f, 0.780941606f, -0.77026391f, -0.365042448f, 0.823263288f, -0.253820866f,
    -0.440156519f, 0.751049101f, -0.184643239f, -0.85985136f, 0.724177361f, 0.514421701f, -0.890157342f, 0.110938601f,
    0.587054253f, -0.689695418f, 0.0333198979f, 0.913688838f, -0.647726953f, -0.657276392f, 0.930014133f, 0.0475522466f,
    -0.724323094f, 0.59847182f, 0.130975321f, -0.938766718f, 0.542204916f, 0.7874493f, -0.939649045f, -0.216211051f,
    0.845936775f, -0.479273945f, -0.302491903f, 0.932435632f, -0.410097092f, -0.899101138f, 0.916975856f, 0.389027953f,
};

AMBSHADOW_DEF const float *ambs_sample_set(int count)
{
#define AMBS__SET_CASE(n) if (count == n) return ambs__set##n;
    AMBS_SAMPLE_SET_COUNTS(AMBS__SET_CASE)
#undef AMBS__SET_CASE
    return NULL;
}

AMBSHADOW_DEF const char *ambs_result_string(ambs_result r)
{
    switch (r) {
    case AMBS_OK:                   return "success";
    case AMBS_ERR_NULL_POINTER:     return "a required pointer is NULL";
    case AMBS_ERR_BAD_SIZE:         return "width or height (a GL target's framebuffer's and rectangle's too) is not in 1..AMBSHADOW_MAX_DIMENSION (nor above GL_MAX_TEXTURE_SIZE on the GL path), the images of one call differ in size, or a GL target's rectangle starts outside its framebuffer (the rest may lie outside: GL clips it)";
    case AMBS_ERR_BAD_STRIDE:       return "a stride is negative, shorter than a row (its width times 1 byte, 4 for RGBA, 4 for floats), or a float image's not a multiple of 4 bytes";
    case AMBS_ERR_TOO_LARGE:        return "the image extent overflows the address space";
    case AMBS_ERR_MISALIGNED:       return "a float buffer is not aligned to float";
    case AMBS_ERR_BAD_ROWS:         return "the row range is not 0 <= y0 <= y1 <= height";
    case AMBS_ERR_OVERLAP:          return "an output buffer overlaps an input it must not";
    case AMBS_ERR_NOT_FINITE:       return "a parameter is NaN or infinite";
    case AMBS_ERR_BAD_SAMPLE_COUNT: return "sample_count is not in 1..AMBS_MAX_SAMPLES (64) with samples of your own, 1..16 with the seed table; a quarter of that interleaved (1..4 with the seed table: samples holds 4 sample_count points)";
    case AMBS_ERR_BAD_SAMPLES:      return "a sample point lies outside [-1, 1]";
    case AMBS_ERR_BAD_SPREAD:       return "spread is negative or above AMBS_MAX_SHIFT (65536) pixels (256 for ambs_ambient_converged)";
    case AMBS_ERR_BAD_OFFSET:       return "offset is not in -AMBS_MAX_SHIFT..AMBS_MAX_SHIFT (65536) pixels (a plan's dx and dy, offset and spread together: within 2 AMBS_MAX_SHIFT + 1)";
    case AMBS_ERR_BAD_THRESHOLD:    return "threshold is not in [0, 1)";
    case AMBS_ERR_BAD_CUTOFF:       return "cutoff is not in (threshold, 1]";
    case AMBS_ERR_BAD_SIGMA:        return "blur sigma is not in 0..AMBS_MAX_BLUR_RADIUS / 3 (21.3) pixels";
    case AMBS_ERR_BAD_TOLERANCE:    return "depth_tolerance is not in [0, 1]";
    case AMBS_ERR_BAD_STRENGTH:     return "strength is not in (0, 1] (a zeroed ambs_composite_params: start from ambs_composite_default())";
    case AMBS_ERR_BAD_LAYER_SPACING: return "layer_spacing is not in 0..255 levels in the params (0 = the seed's 4), or not 1..255 in a plan";
    case AMBS_ERR_BAD_SPRITE:       return "the sprite count is below 0, or a sprite has no pixels (CPU) or no texture GL knows (GL), a bad size or stride, a cell (src_*) outside its image, or a flip other than AMBS_FLIP_X | AMBS_FLIP_Y";
    case AMBS_ERR_BAD_ARGUMENT:     return "an argument is not one its field allows: an enum (blur shape, blend, quality level, GL texture id) out of range, a flag (interleave, half_resolution, depth_is_float) not 0 or 1, ambs_shade's band_rows not 0..AMBSHADOW_MAX_DIMENSION, a glsl_version of 64 characters or more, or half_resolution with a float depth on GL";
    case AMBS_ERR_OUT_OF_MEMORY:    return "out of memory";
    case AMBS_ERR_GL_LOAD:          return "a required GL function could not be loaded (GL 3.3 or GLES 3.0 needed)";
    case AMBS_ERR_GL_COMPILE:       return "a shader failed to compile (ambs_gl_create: its log says why; ambs_gl_prepare: the plan runs on the general program)";
    case AMBS_ERR_GL_LINK:          return "a program failed to link (see the log)";
    case AMBS_ERR_GL_FRAMEBUFFER:   return "a framebuffer is incomplete";
    case AMBS_ERR_GL_NOT_SIZED:     return "ambs_gl_resize has not been called";
    case AMBS_ERR_SCRATCH_TOO_SMALL: return "scratch is NULL or smaller than ambs_shade_scratch_size() for this blur plan (a sigma that animates: size it for the largest)";
    case AMBS_ERR_GL_BAD_NAME:      return "a texture or framebuffer name is not one this GL context knows (never created, or deleted)";
    case AMBS_ERR_BAD_PLAN:         return "a plan breaks the rules beside its struct: an ambient plan's level_min, level_max, cutoff_q, depth_scale or tap_weight differs from what ambs_ambient_plan_init derives from its threshold, cutoff, layer_spacing, count and layer table (level_of included), or it gives a pattern origin (layer_pattern_x/y) to a layer past its table's; a blur plan's radius is not 0..AMBS_MAX_BLUR_RADIUS, its weights are not 0..65536 summing to 65536, depth_aware is not 0 or 1, tolerance_levels is not 0..255, or a depth-aware plan's centre weight is 0";
    case AMBS_ERR_HALF_RESOLUTION:  return "a half-resolution ambient plan where a full-size one is needed (ambs_shade: run ambs_downsample_u8, ambs_ambient_u8 and ambs_upsample_u8, then the blur and composite)";
    case AMBS_ERR_BAD_LAYERS:       return "a layer table is not 1..AMBS_MAX_LAYERS (64) strictly increasing depth levels, or comes with a layer_spacing other than 0 or 4 (the table replaces the spacing), or a plan's table was edited without ambs_ambient_plan_init";
    case AMBS_RESULT_COUNT:         break;
    }
    return "unknown ambshadow result code";
}

/* ---- validation -------------------------------------------------------- */

static int ambs__finite(float v) { return v == v && v - v == 0.0f; }

/* Checks one image and returns its stride in bytes (0 = packed) through
   *stride_out. elem is the size a pointer and stride must be aligned to. */
static ambs_result ambs__check_image(const void *p, int width, int height,
                                     int stride, int pixel_bytes, int elem,
                                     size_t *stride_out)
{
    size_t row, extent;
    if (!p) return AMBS_ERR_NULL_POINTER;
    if (width <= 0 || height <= 0 || width > AMBSHADOW_MAX_DIMENSION ||
        height > AMBSHADOW_MAX_DIMENSION)
        return AMBS_ERR_BAD_SIZE;
    row = (size_t)width * (size_t)pixel_bytes;
    if (stride < 0) return AMBS_ERR_BAD_STRIDE;
    if (stride == 0) stride_out[0] = row;
    else stride_out[0] = (size_t)stride;
    if (stride_out[0] < row || stride_out[0] % (size_t)elem != 0)
        return AMBS_ERR_BAD_STRIDE;
    if ((uintptr_t)p % (uintptr_t)elem != 0) return AMBS_ERR_MISALIGNED;
    if (stride_out[0] > (SIZE_MAX - row) / (size_t)height) return AMBS_ERR_TOO_LARGE;
    extent = stride_out[0] * (size_t)(height - 1) + row;
    if ((uintptr_t)p > UINTPTR_MAX - extent) return AMBS_ERR_TOO_LARGE;
    return AMBS_OK;
}

/* Whether two validated images, a_rows rows of a_row bytes a_stride
   apart and b's likewise, share a byte. Where their strides differ (or
   pass 2^40), or a row is longer than the stride (a byte range as one
   row, ambs__overlaps_image): whether their byte ranges [first, last)
   intersect, which is exact for a range longer than b's gaps. With one
   stride s, exactly: row i of a, [a0 + i s, + aw), meets row j of b where
   b's row starts less than aw after a's and less than bw before it, that
   is d + k s in (-bw, aw) for d = b0 - a0 and k = j - i in [-(a_rows - 1),
   b_rows - 1]; aw, bw <= s, so only k1, the largest k with d + k s < aw,
   and k1 - 1 can (two images side by side in one buffer, an atlas, share
   none). */
static int ambs__overlap_rows(const void *a, size_t a_stride, size_t a_row, int a_rows, const void *b,
                              size_t b_stride, size_t b_row, int b_rows)
{
    uintptr_t a0 = (uintptr_t)a, a1 = a0 + a_stride * (uintptr_t)(a_rows - 1) + a_row;
    uintptr_t b0 = (uintptr_t)b, b1 = b0 + b_stride * (uintptr_t)(b_rows - 1) + b_row;
    long long s, d, top, k, i;
    if (!(a0 < b1 && b0 < a1)) return 0;
    if (a_stride != b_stride || a_stride >> 20 >> 20 != 0 || a_row > a_stride || b_row > b_stride) return 1;
    s = (long long)a_stride;
    d = b0 >= a0 ? (long long)(b0 - a0) : -(long long)(a0 - b0); /* |d|, |i s| <= rows s + aw: s < 2^40 keeps 64 bits */
    top = (long long)a_row - 1 - d; /* k1 = floor(top / s) */
    k = top >= 0 ? top / s : -((-top + s - 1) / s);
    for (i = k - 1; i <= k; ++i)
        if (i > -(long long)a_rows && i < (long long)b_rows && d + i * s > -(long long)b_row && d + i * s < (long long)a_row)
            return 1;
    return 0;
}

/* The same for two images of one size, a_px and b_px bytes a pixel */
static int ambs__overlap(const void *a, size_t a_stride, int a_px, const void *b,
                         size_t b_stride, int b_px, int width, int height)
{
    return ambs__overlap_rows(a, a_stride, (size_t)width * (size_t)a_px, height, b, b_stride,
                              (size_t)width * (size_t)b_px, height);
}

/* Whether the n bytes at p meet a validated image: the bytes as one row
   at the image's stride */
static int ambs__overlaps_image(const void *p, size_t n, const void *img, size_t stride, int px, int width,
                                int height)
{
    return ambs__overlap_rows(p, stride, n, 1, img, stride, (size_t)width * (size_t)px, height);
}

static ambs_result ambs__check_rows(int height, int y0, int y1)
{
    return (y0 < 0 || y1 > height || y0 > y1) ? AMBS_ERR_BAD_ROWS : AMBS_OK;
}

static int ambs__clamp(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }

/* Exact for 0 <= x <= 255 * 255: x / 255 never lies on a half. */
static int ambs__div255(int x) { return (x + 127) / 255; }

AMBSHADOW_DEF ambs_image ambs_image_make(const void *pixels, int width, int height, int stride)
{
    ambs_image im;
    memcpy(&im.pixels, &pixels, sizeof pixels); /* the const goes: the calls write only their outputs */
    im.width = width;
    im.height = height;
    im.stride = stride;
    return im;
}

/* Whether image a has image b's size (half: AMBS_HALF_SIZE of it). An
   image without pixels fits: its pass's own checks decide (NULL where one
   is needed, none where the call allows it). */
static int ambs__image_fits(ambs_image a, ambs_image b, int half)
{
    if (!a.pixels || !b.pixels) return 1;
    return half ? a.width == AMBS_HALF_SIZE(b.width) && a.height == AMBS_HALF_SIZE(b.height)
                : a.width == b.width && a.height == b.height;
}

/* ==========================================================================
   [1] THE OP LAYER AND THE CPU DISPATCH
   Inside: which vector targets this build compiles (SSE2, AVX2, AVX-512BW,
   NEON, WASM SIMD128), each target's operations (ambs__s2_load, ...), the
   kernels' generic names (ambs__v_load, ...) and the kernel table
   (ambs__kernels). The kernels themselves are written in the blocks of
   their passes; block [11], at the end, compiles them once per target.
   Tests: every kernel against its reference on every target (test_cpu_sse2,
   _avx2, _avx512, _aarch64, _armv7, _wasm_simd128; docs/testing.md).
   ========================================================================== */

/* ---- the SIMD layer ---------------------------------------------------------
   One set of operations per target, the same names with the target's
   prefix: s2 (SSE2: x86-64, MSVC's _M_X64 / _M_AMD64 / _M_IX86_FP >= 2),
   a2 (AVX2: with -mavx2, or compiled beside SSE2 with a target attribute and
   picked at run time where the CPU has it), a5 (AVX-512 F + BW, likewise:
   -mavx512bw, or picked at run time before AVX2), ne (NEON: AArch64, ARMv7
   with NEON), wa (WASM SIMD128 under emscripten -msimd128). V8 is a vector
   of unsigned bytes, V16 of unsigned 16-bit lanes (the same type but on
   NEON), M a lane mask from a compare (a V8 of 255 / 0, a bit mask on
   AVX-512), VF a vector of single floats and MF its compares' mask;
   lo16/hi16 widen the low/high bytes and pack16 narrows them
   back in the same order (on AVX2 and AVX-512 both work within 128-bit
   lanes, which cancels out).
   Each kernel below is written once against these, as code (see "the
   kernels' names, and the targets"), and compiled once per target; the
   scalar reference stays the truth (the tests hold every target to it).
   AMBSHADOW_NO_SIMD: none of this. AMBSHADOW_NO_RUNTIME_DISPATCH: no AVX2
   or AVX-512 unless the compiler targets them. AMBSHADOW_NO_AVX512: no
   AVX-512. */
#if !defined(AMBSHADOW_NO_SIMD)
#if defined(__SSE2__) || defined(_M_X64) || defined(_M_AMD64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2)
#define AMBS__SSE2 1
#include <emmintrin.h>
#if defined(__AVX2__)
#define AMBS__AVX2 1 /* the compiler targets it: no dispatch */
#include <immintrin.h>
#define AMBS__A2_ATTR
#elif !defined(AMBSHADOW_NO_RUNTIME_DISPATCH) && (defined(__x86_64__) || defined(_M_X64) || defined(_M_AMD64)) && \
    (defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 5) || defined(_MSC_VER))
#define AMBS__AVX2 2 /* compiled beside SSE2, picked at run time */
#include <immintrin.h>
#if defined(_MSC_VER) && !defined(__clang__)
#include <intrin.h>
#define AMBS__A2_ATTR
#else
#define AMBS__A2_ATTR __attribute__((target("avx2")))
#endif
#endif
#if defined(__AVX512BW__) && !defined(AMBSHADOW_NO_AVX512)
#define AMBS__AVX512 1 /* the compiler targets it: no dispatch */
#define AMBS__A5_ATTR
#elif AMBS__AVX2 && !defined(AMBSHADOW_NO_RUNTIME_DISPATCH) && !defined(AMBSHADOW_NO_AVX512) && \
    (defined(__x86_64__) || defined(_M_X64) || defined(_M_AMD64)) &&                                \
    (defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 7) || (defined(_MSC_VER) && _MSC_VER >= 1920))
#define AMBS__AVX512 2 /* compiled beside AVX2, picked at run time */
#if defined(_MSC_VER) && !defined(__clang__)
#define AMBS__A5_ATTR
#else
#define AMBS__A5_ATTR __attribute__((target("avx2,avx512f,avx512bw")))
#endif
#endif
#elif defined(__ARM_NEON) || defined(__ARM_NEON__)
#define AMBS__NEON 1
#include <arm_neon.h>
#elif defined(__wasm_simd128__)
#define AMBS__WASM 1
#include <wasm_simd128.h>
#endif
#endif
#if AMBS__AVX2 == 2 || AMBS__AVX512 == 2
#define AMBS__DISPATCH 1 /* some kernel is picked at run time */
#else
#define AMBS__DISPATCH 0
#endif

/* Kept out of line: a rarer path that would crowd the hot loop it sits in. */
#if defined(_MSC_VER) && !defined(__clang__)
#define AMBS__NOINLINE __declspec(noinline)
#elif defined(__GNUC__) || defined(__clang__)
#define AMBS__NOINLINE __attribute__((noinline))
#else
#define AMBS__NOINLINE
#endif

#ifdef AMBS__SSE2
typedef __m128i ambs__s2_V8;
typedef __m128i ambs__s2_M; /* a lane mask: 255 or 0 */
typedef __m128i ambs__s2_V16;
enum { AMBS__s2_LANES = 16 };
#define AMBS__s2_ATTR
#define AMBS__s2_NAME "sse2"
#define AMBS__s2_RUNS 1
#define AMBS__s2_F32 1
#define AMBS__s2_DIVF 1 /* an IEEE division (ARMv7's NEON has none) */
#define AMBS__s2_TABLE8 0 /* no byte table lookup (pshufb is SSSE3) */
#define AMBS__s2_TABLE64 0
#define AMBS__s2_SUMIX(j) (j) /* where pixel j's 16-bit sum lands: lo16 then hi16, in order */
#define ambs__s2_load(p) _mm_loadu_si128((const __m128i *)(const void *)(p))
#define ambs__s2_store(p, v) _mm_storeu_si128((__m128i *)(void *)(p), v)
#define ambs__s2_store16(p, v) _mm_storeu_si128((__m128i *)(void *)(p), v)
#define ambs__s2_zero() _mm_setzero_si128()
#define ambs__s2_splat8(x) _mm_set1_epi8((char)(x))
#define ambs__s2_splat16(x) _mm_set1_epi16((short)(x))
#define ambs__s2_subs_u8(a, b) _mm_subs_epu8(a, b)
#define ambs__s2_max_u8(a, b) _mm_max_epu8(a, b)
#define ambs__s2_min_u8(a, b) _mm_min_epu8(a, b)
#define ambs__s2_le8(a, b) _mm_cmpeq_epi8(_mm_subs_epu8(a, b), _mm_setzero_si128())
#define ambs__s2_dec_where(n, m) _mm_sub_epi8(n, m) /* a true mask byte is 255: -1 */
#define ambs__s2_add_where(acc, m, u) _mm_add_epi8(acc, _mm_and_si128(u, m))
#define ambs__s2_sub8(a, b) _mm_sub_epi8(a, b)
#define ambs__s2_add8(a, b) _mm_add_epi8(a, b)
#define ambs__s2_allzero(v) (_mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_setzero_si128())) == 0xFFFF)
#define ambs__s2_lo16(v) _mm_unpacklo_epi8(v, _mm_setzero_si128())
#define ambs__s2_hi16(v) _mm_unpackhi_epi8(v, _mm_setzero_si128())
#define ambs__s2_lo32(v) _mm_unpacklo_epi16(v, _mm_setzero_si128())
#define ambs__s2_hi32(v) _mm_unpackhi_epi16(v, _mm_setzero_si128())
#define ambs__s2_pack16(lo, hi) _mm_packus_epi16(lo, hi)
#define ambs__s2_add16(a, b) _mm_add_epi16(a, b)
#define ambs__s2_sub16(a, b) _mm_sub_epi16(a, b)
#define ambs__s2_mul16(a, b) _mm_mullo_epi16(a, b)
#define ambs__s2_adds_u16(a, b) _mm_adds_epu16(a, b)
#define ambs__s2_subs_u16(a, b) _mm_subs_epu16(a, b)
#define ambs__s2_and16(a, b) _mm_and_si128(a, b)
#define ambs__s2_shl16(v, n) _mm_sll_epi16(v, _mm_cvtsi32_si128(n))
#define ambs__s2_shr16(v, n) _mm_srl_epi16(v, _mm_cvtsi32_si128(n))
#define ambs__s2_sar16(v, n) _mm_sra_epi16(v, _mm_cvtsi32_si128(n))
#define ambs__s2_or16(a, b) _mm_or_si128(a, b)
#define ambs__s2_sel(m, a, b) _mm_or_si128(_mm_andnot_si128(m, a), _mm_and_si128(m, b)) /* m ? b : a */
typedef __m128i ambs__s2_V32;
#define ambs__s2_splat32(x) _mm_set1_epi32(x)
#define ambs__s2_add32(a, b) _mm_add_epi32(a, b)
#define ambs__s2_shr32_16(a) _mm_srli_epi32(a, 16)
#define ambs__s2_merge_hi16(e, o) _mm_or_si128(_mm_srli_epi32(e, 16), _mm_and_si128(o, _mm_set1_epi32((int)0xffff0000u)))
#define ambs__s2_sub32(a, b) _mm_sub_epi32(a, b)
#define ambs__s2_shr32(v, n) _mm_srl_epi32(v, _mm_cvtsi32_si128(n))
#define ambs__s2_mulhi16(a, b) _mm_mulhi_epu16(a, b)
#define ambs__s2_pack32(lo, hi) _mm_packs_epi32(lo, hi)
#define ambs__s2_mulw_lo(a, b) _mm_unpacklo_epi16(_mm_mullo_epi16(a, b), _mm_mulhi_epu16(a, b))
#define ambs__s2_mulw_hi(a, b) _mm_unpackhi_epi16(_mm_mullo_epi16(a, b), _mm_mulhi_epu16(a, b))
#define ambs__s2_zip16_lo(a, b) _mm_unpacklo_epi16(a, b)
#define ambs__s2_zip16_hi(a, b) _mm_unpackhi_epi16(a, b)
#define ambs__s2_madd16(a, b) _mm_madd_epi16(a, b)
#define ambs__s2_load16(p) _mm_loadu_si128((const __m128i *)(const void *)(p))
#define ambs__s2_alpha16(v) _mm_shufflehi_epi16(_mm_shufflelo_epi16(v, 0xff), 0xff) /* lane 3 of each 4 in all 4 */
/* single floats: VF, and MF a lane mask of all-ones / zero floats */
typedef __m128 ambs__s2_VF;
typedef __m128 ambs__s2_MF;
#define ambs__s2_loadf(p) _mm_loadu_ps(p)
#define ambs__s2_storef(p, v) _mm_storeu_ps(p, v)
#define ambs__s2_splatf(x) _mm_set1_ps(x)
#define ambs__s2_subf(a, b) _mm_sub_ps(a, b)
#define ambs__s2_mulf(a, b) _mm_mul_ps(a, b)
#define ambs__s2_minf(a, b) _mm_min_ps(a, b)
#define ambs__s2_maxf(a, b) _mm_max_ps(a, b)
#define ambs__s2_betweenf(d, lo, hi) _mm_and_ps(_mm_cmplt_ps(d, hi), _mm_cmpgt_ps(d, lo)) /* lo < d < hi */
#define ambs__s2_subf_where(a, m, t) _mm_sub_ps(a, _mm_and_ps(t, m))
#define ambs__s2_maskf(p) _mm_loadu_ps((const float *)(const void *)(p)) /* 32-bit lanes of all-ones / 0 */
#define ambs__s2_self(m, a, b) _mm_or_ps(_mm_andnot_ps(m, a), _mm_and_ps(m, b))
/* 32-bit lanes to floats and back (truncating), for the depth-aware division */
#define ambs__s2_i2f(v) _mm_cvtepi32_ps(v)
#define ambs__s2_f2i(v) _mm_cvttps_epi32(v)
#define ambs__s2_addf(a, b) _mm_add_ps(a, b)
#define ambs__s2_divf(a, b) _mm_div_ps(a, b) /* IEEE: the nearest float */
#if AMBS__AVX2 != 1
/* 4 bytes, each repeated 4 times (one ambient byte per RGBA pixel) */
static __m128i ambs__s2_spread(const unsigned char *p)
{
    int v;
    __m128i x;
    memcpy(&v, p, 4);
    x = _mm_cvtsi32_si128(v);
    x = _mm_unpacklo_epi8(x, x);
    return _mm_unpacklo_epi16(x, x);
}
#endif
#endif

#ifdef AMBS__AVX2
typedef __m256i ambs__a2_V8;
typedef __m256i ambs__a2_M; /* a lane mask: 255 or 0 */
typedef __m256i ambs__a2_V16;
enum { AMBS__a2_LANES = 32 };
#define AMBS__a2_ATTR AMBS__A2_ATTR
#define AMBS__a2_NAME "avx2"
#if AMBS__AVX2 == 2
#define AMBS__a2_RUNS ambs__cpu_has_avx2()
#else
#define AMBS__a2_RUNS 1
#endif
#define AMBS__a2_F32 1
#define AMBS__a2_DIVF 1
#define AMBS__a2_TABLE8 1
#define AMBS__a2_TABLE64 0 /* no 16-bit lane permute across the register */
/* AVX2 widens within 128-bit halves, which swaps bits 3 and 4 of the index */
#define AMBS__a2_SUMIX(j) (((j) & ~24) | (((j) & 8) << 1) | (((j) & 16) >> 1))
#define ambs__a2_load(p) _mm256_loadu_si256((const __m256i *)(const void *)(p))
#define ambs__a2_store(p, v) _mm256_storeu_si256((__m256i *)(void *)(p), v)
#define ambs__a2_store16(p, v) _mm256_storeu_si256((__m256i *)(void *)(p), v)
#define ambs__a2_zero() _mm256_setzero_si256()
#define ambs__a2_splat8(x) _mm256_set1_epi8((char)(x))
#define ambs__a2_splat16(x) _mm256_set1_epi16((short)(x))
#define ambs__a2_subs_u8(a, b) _mm256_subs_epu8(a, b)
#define ambs__a2_max_u8(a, b) _mm256_max_epu8(a, b)
#define ambs__a2_min_u8(a, b) _mm256_min_epu8(a, b)
#define ambs__a2_le8(a, b) _mm256_cmpeq_epi8(_mm256_subs_epu8(a, b), _mm256_setzero_si256())
#define ambs__a2_dec_where(n, m) _mm256_sub_epi8(n, m)
#define ambs__a2_add_where(acc, m, u) _mm256_add_epi8(acc, _mm256_and_si256(u, m))
#define ambs__a2_sub8(a, b) _mm256_sub_epi8(a, b)
#define ambs__a2_add8(a, b) _mm256_add_epi8(a, b)
#define ambs__a2_allzero(v) _mm256_testz_si256(v, v)
#define ambs__a2_lo16(v) _mm256_unpacklo_epi8(v, _mm256_setzero_si256())
#define ambs__a2_zip8_lo(a, b) _mm256_unpacklo_epi8(a, b)
#define ambs__a2_zip8_hi(a, b) _mm256_unpackhi_epi8(a, b)
#define ambs__a2_table8(p) _mm256_broadcastsi128_si256(_mm_loadu_si128((const __m128i *)(const void *)(p)))
#define ambs__a2_lookup8(t, i) _mm256_shuffle_epi8(t, i)
#define ambs__a2_low4(v) _mm256_and_si256(v, _mm256_set1_epi8(15))
#define ambs__a2_hi16(v) _mm256_unpackhi_epi8(v, _mm256_setzero_si256())
#define ambs__a2_lo32(v) _mm256_unpacklo_epi16(v, _mm256_setzero_si256())
#define ambs__a2_hi32(v) _mm256_unpackhi_epi16(v, _mm256_setzero_si256())
#define ambs__a2_pack16(lo, hi) _mm256_packus_epi16(lo, hi)
#define ambs__a2_add16(a, b) _mm256_add_epi16(a, b)
#define ambs__a2_sub16(a, b) _mm256_sub_epi16(a, b)
#define ambs__a2_mul16(a, b) _mm256_mullo_epi16(a, b)
#define ambs__a2_adds_u16(a, b) _mm256_adds_epu16(a, b)
#define ambs__a2_subs_u16(a, b) _mm256_subs_epu16(a, b)
#define ambs__a2_and16(a, b) _mm256_and_si256(a, b)
#define ambs__a2_shl16(v, n) _mm256_sll_epi16(v, _mm_cvtsi32_si128(n))
#define ambs__a2_shr16(v, n) _mm256_srl_epi16(v, _mm_cvtsi32_si128(n))
#define ambs__a2_sar16(v, n) _mm256_sra_epi16(v, _mm_cvtsi32_si128(n))
#define ambs__a2_or16(a, b) _mm256_or_si256(a, b)
#define ambs__a2_sel(m, a, b) _mm256_blendv_epi8(a, b, m)
typedef __m256i ambs__a2_V32;
#define ambs__a2_splat32(x) _mm256_set1_epi32(x)
#define ambs__a2_add32(a, b) _mm256_add_epi32(a, b)
#define ambs__a2_shr32_16(a) _mm256_srli_epi32(a, 16)
#define ambs__a2_merge_hi16(e, o) _mm256_or_si256(_mm256_srli_epi32(e, 16), _mm256_and_si256(o, _mm256_set1_epi32((int)0xffff0000u)))
#define ambs__a2_sub32(a, b) _mm256_sub_epi32(a, b)
#define ambs__a2_shr32(v, n) _mm256_srl_epi32(v, _mm_cvtsi32_si128(n))
#define ambs__a2_mulhi16(a, b) _mm256_mulhi_epu16(a, b)
#define ambs__a2_pack32(lo, hi) _mm256_packs_epi32(lo, hi)
#define ambs__a2_mulw_lo(a, b) _mm256_unpacklo_epi16(_mm256_mullo_epi16(a, b), _mm256_mulhi_epu16(a, b))
#define ambs__a2_mulw_hi(a, b) _mm256_unpackhi_epi16(_mm256_mullo_epi16(a, b), _mm256_mulhi_epu16(a, b))
#define ambs__a2_zip16_lo(a, b) _mm256_unpacklo_epi16(a, b)
#define ambs__a2_zip16_hi(a, b) _mm256_unpackhi_epi16(a, b)
#define ambs__a2_madd16(a, b) _mm256_madd_epi16(a, b)
#define ambs__a2_load16(p) _mm256_loadu_si256((const __m256i *)(const void *)(p))
#define ambs__a2_alpha16(v) _mm256_shufflehi_epi16(_mm256_shufflelo_epi16(v, 0xff), 0xff)
typedef __m256 ambs__a2_VF;
typedef __m256 ambs__a2_MF;
#define ambs__a2_loadf(p) _mm256_loadu_ps(p)
#define ambs__a2_storef(p, v) _mm256_storeu_ps(p, v)
#define ambs__a2_splatf(x) _mm256_set1_ps(x)
#define ambs__a2_subf(a, b) _mm256_sub_ps(a, b)
#define ambs__a2_mulf(a, b) _mm256_mul_ps(a, b)
#define ambs__a2_minf(a, b) _mm256_min_ps(a, b)
#define ambs__a2_maxf(a, b) _mm256_max_ps(a, b)
#define ambs__a2_betweenf(d, lo, hi) _mm256_and_ps(_mm256_cmp_ps(d, hi, _CMP_LT_OQ), _mm256_cmp_ps(d, lo, _CMP_GT_OQ))
#define ambs__a2_subf_where(a, m, t) _mm256_sub_ps(a, _mm256_and_ps(t, m))
#define ambs__a2_maskf(p) _mm256_loadu_ps((const float *)(const void *)(p))
#define ambs__a2_self(m, a, b) _mm256_blendv_ps(a, b, m)
#define ambs__a2_i2f(v) _mm256_cvtepi32_ps(v)
#define ambs__a2_f2i(v) _mm256_cvttps_epi32(v)
#define ambs__a2_addf(a, b) _mm256_add_ps(a, b)
#define ambs__a2_divf(a, b) _mm256_div_ps(a, b)
#if AMBS__AVX512 != 1
/* 8 bytes, each repeated 4 times */
static AMBS__A2_ATTR __m256i ambs__a2_spread(const unsigned char *p)
{
    const __m256i idx = _mm256_setr_epi8(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3,
                                         4, 4, 4, 4, 5, 5, 5, 5, 6, 6, 6, 6, 7, 7, 7, 7);
    __m128i x = _mm_loadl_epi64((const __m128i *)(const void *)p);
    return _mm256_shuffle_epi8(_mm256_broadcastsi128_si256(x), idx);
}
#endif
#endif

#ifdef AMBS__AVX512
/* AVX-512BW: 64 byte lanes. Compares give bit masks (M), so the casting
   test, its count and its masked sum are one instruction each. The
   all-lanes maskz_ forms of srli/srl/min/max/broadcast are the plain
   instructions: GCC's plain ones start from _mm512_undefined_*(), which
   g++ 12 -O2 reports as uninitialised once they are inlined here. */
typedef __m512i ambs__a5_V8;
typedef __m512i ambs__a5_V16;
typedef __mmask64 ambs__a5_M;
enum { AMBS__a5_LANES = 64 };
#define AMBS__a5_ATTR AMBS__A5_ATTR
#define AMBS__a5_NAME "avx512bw"
#if AMBS__AVX512 == 2
#define AMBS__a5_RUNS ambs__cpu_has_avx512()
#else
#define AMBS__a5_RUNS 1
#endif
#define AMBS__a5_F32 1
#define AMBS__a5_DIVF 1
#define AMBS__a5_TABLE8 1
#define AMBS__a5_TABLE64 1 /* vpermt2w: 64 16-bit entries (AVX-512BW) */
/* pixel 16 l + 8 h + i (128-bit lane l, half h) at 32 h + 8 l + i */
#define AMBS__a5_SUMIX(j) (((j) & 7) | (((j) & 8) << 2) | (((j) & 48) >> 1))
#define ambs__a5_load(p) _mm512_loadu_si512((const void *)(p))
#define ambs__a5_store(p, v) _mm512_storeu_si512((void *)(p), v)
#define ambs__a5_store16(p, v) _mm512_storeu_si512((void *)(p), v)
#define ambs__a5_zero() _mm512_setzero_si512()
#define ambs__a5_splat8(x) _mm512_set1_epi8((char)(x))
#define ambs__a5_splat16(x) _mm512_set1_epi16((short)(x))
#define ambs__a5_subs_u8(a, b) _mm512_subs_epu8(a, b)
#define ambs__a5_max_u8(a, b) _mm512_max_epu8(a, b)
#define ambs__a5_min_u8(a, b) _mm512_min_epu8(a, b)
#define ambs__a5_le8(a, b) _mm512_cmple_epu8_mask(a, b)
#define ambs__a5_dec_where(n, m) _mm512_mask_sub_epi8(n, m, n, _mm512_set1_epi8(-1))
#define ambs__a5_add_where(acc, m, u) _mm512_mask_add_epi8(acc, m, acc, u)
#define ambs__a5_sub8(a, b) _mm512_sub_epi8(a, b)
#define ambs__a5_add8(a, b) _mm512_add_epi8(a, b)
#define ambs__a5_allzero(v) (_mm512_test_epi64_mask(v, v) == 0)
#define ambs__a5_lo16(v) _mm512_unpacklo_epi8(v, _mm512_setzero_si512())
#define ambs__a5_zip8_lo(a, b) _mm512_unpacklo_epi8(a, b)
#define ambs__a5_zip8_hi(a, b) _mm512_unpackhi_epi8(a, b)
#define ambs__a5_table8(p) _mm512_maskz_broadcast_i32x4((__mmask16)-1, _mm_loadu_si128((const __m128i *)(const void *)(p)))
#define ambs__a5_lookup8(t, i) _mm512_shuffle_epi8(t, i)
#define ambs__a5_lookup64_16(t0, t1, i) _mm512_permutex2var_epi16(t0, i, t1)
#define ambs__a5_pairsum8(v) _mm512_maddubs_epi16(v, _mm512_set1_epi8(1))
#define ambs__a5_low4(v) _mm512_and_si512(v, _mm512_set1_epi8(15))
#define ambs__a5_hi16(v) _mm512_unpackhi_epi8(v, _mm512_setzero_si512())
#define ambs__a5_lo32(v) _mm512_unpacklo_epi16(v, _mm512_setzero_si512())
#define ambs__a5_hi32(v) _mm512_unpackhi_epi16(v, _mm512_setzero_si512())
#define ambs__a5_pack16(lo, hi) _mm512_packus_epi16(lo, hi)
#define ambs__a5_add16(a, b) _mm512_add_epi16(a, b)
#define ambs__a5_sub16(a, b) _mm512_sub_epi16(a, b)
#define ambs__a5_mul16(a, b) _mm512_mullo_epi16(a, b)
#define ambs__a5_adds_u16(a, b) _mm512_adds_epu16(a, b)
#define ambs__a5_subs_u16(a, b) _mm512_subs_epu16(a, b)
#define ambs__a5_and16(a, b) _mm512_and_si512(a, b)
#define ambs__a5_shl16(v, n) _mm512_sll_epi16(v, _mm_cvtsi32_si128(n))
#define ambs__a5_shr16(v, n) _mm512_srl_epi16(v, _mm_cvtsi32_si128(n))
#define ambs__a5_sar16(v, n) _mm512_sra_epi16(v, _mm_cvtsi32_si128(n))
#define ambs__a5_or16(a, b) _mm512_or_si512(a, b)
#define ambs__a5_sel(m, a, b) _mm512_mask_blend_epi8(_mm512_movepi8_mask(m), a, b)
typedef __m512i ambs__a5_V32;
#define ambs__a5_splat32(x) _mm512_set1_epi32(x)
#define ambs__a5_add32(a, b) _mm512_add_epi32(a, b)
#define ambs__a5_shr32_16(a) _mm512_maskz_srli_epi32((__mmask16)-1, a, 16)
/* 0xf8: a | (b & c) */
#define ambs__a5_merge_hi16(e, o) _mm512_ternarylogic_epi32(ambs__a5_shr32_16(e), o, _mm512_set1_epi32((int)0xffff0000u), 0xf8)
#define ambs__a5_sub32(a, b) _mm512_sub_epi32(a, b)
#define ambs__a5_shr32(v, n) _mm512_maskz_srl_epi32((__mmask16)-1, v, _mm_cvtsi32_si128(n))
#define ambs__a5_mulhi16(a, b) _mm512_mulhi_epu16(a, b)
#define ambs__a5_pack32(lo, hi) _mm512_packs_epi32(lo, hi)
#define ambs__a5_mulw_lo(a, b) _mm512_unpacklo_epi16(_mm512_mullo_epi16(a, b), _mm512_mulhi_epu16(a, b))
#define ambs__a5_mulw_hi(a, b) _mm512_unpackhi_epi16(_mm512_mullo_epi16(a, b), _mm512_mulhi_epu16(a, b))
#define ambs__a5_zip16_lo(a, b) _mm512_unpacklo_epi16(a, b)
#define ambs__a5_zip16_hi(a, b) _mm512_unpackhi_epi16(a, b)
#define ambs__a5_madd16(a, b) _mm512_madd_epi16(a, b)
#define ambs__a5_load16(p) _mm512_loadu_si512((const void *)(p))
#define ambs__a5_alpha16(v) _mm512_shufflehi_epi16(_mm512_shufflelo_epi16(v, 0xff), 0xff)
typedef __m512 ambs__a5_VF;
typedef __mmask16 ambs__a5_MF;
#define ambs__a5_loadf(p) _mm512_loadu_ps(p)
#define ambs__a5_storef(p, v) _mm512_storeu_ps(p, v)
#define ambs__a5_splatf(x) _mm512_set1_ps(x)
#define ambs__a5_subf(a, b) _mm512_sub_ps(a, b)
#define ambs__a5_mulf(a, b) _mm512_mul_ps(a, b)
#define ambs__a5_minf(a, b) _mm512_maskz_min_ps((__mmask16)-1, a, b)
#define ambs__a5_maxf(a, b) _mm512_maskz_max_ps((__mmask16)-1, a, b)
#define ambs__a5_betweenf(d, lo, hi) \
    (_mm512_cmp_ps_mask(d, hi, _CMP_LT_OQ) & _mm512_cmp_ps_mask(d, lo, _CMP_GT_OQ))
#define ambs__a5_subf_where(a, m, t) _mm512_mask_sub_ps(a, m, a, t)
#define ambs__a5_maskf(p) _mm512_test_epi32_mask(_mm512_loadu_si512(p), _mm512_loadu_si512(p))
#define ambs__a5_self(m, a, b) _mm512_mask_blend_ps(m, a, b)
#define ambs__a5_i2f(v) _mm512_maskz_cvtepi32_ps((__mmask16)-1, v)
#define ambs__a5_f2i(v) _mm512_maskz_cvttps_epi32((__mmask16)-1, v)
#define ambs__a5_addf(a, b) _mm512_add_ps(a, b)
#define ambs__a5_divf(a, b) _mm512_div_ps(a, b)
/* 16 bytes, each repeated 4 times: every 128-bit lane holds them all, and
   lane l takes bytes 4l .. 4l + 3 */
static AMBS__A5_ATTR __m512i ambs__a5_spread(const unsigned char *p)
{
    const __m512i idx = _mm512_set_epi32(0x0f0f0f0f, 0x0e0e0e0e, 0x0d0d0d0d, 0x0c0c0c0c, 0x0b0b0b0b, 0x0a0a0a0a,
                                         0x09090909, 0x08080808, 0x07070707, 0x06060606, 0x05050505, 0x04040404,
                                         0x03030303, 0x02020202, 0x01010101, 0x00000000);
    const __m128i bytes = _mm_loadu_si128((const __m128i *)(const void *)p);
    return _mm512_shuffle_epi8(_mm512_maskz_broadcast_i32x4((__mmask16)-1, bytes), idx);
}
#endif

#ifdef AMBS__NEON
typedef uint8x16_t ambs__ne_V8;
typedef uint8x16_t ambs__ne_M; /* a lane mask: 255 or 0 */
typedef uint16x8_t ambs__ne_V16;
enum { AMBS__ne_LANES = 16 };
#define AMBS__ne_ATTR
#define AMBS__ne_NAME "neon"
#define AMBS__ne_RUNS 1
#define AMBS__ne_SUMIX(j) (j)
#define ambs__ne_load(p) vld1q_u8((const uint8_t *)(p))
#define ambs__ne_store(p, v) vst1q_u8((uint8_t *)(p), v)
#define ambs__ne_store16(p, v) vst1q_u16((uint16_t *)(void *)(p), v)
#define ambs__ne_zero() vdupq_n_u8(0)
#define ambs__ne_splat8(x) vdupq_n_u8((uint8_t)(x))
#define ambs__ne_splat16(x) vdupq_n_u16((uint16_t)(x))
#define ambs__ne_subs_u8(a, b) vqsubq_u8(a, b)
#define ambs__ne_max_u8(a, b) vmaxq_u8(a, b)
#define ambs__ne_min_u8(a, b) vminq_u8(a, b)
#define ambs__ne_le8(a, b) vcleq_u8(a, b)
#define ambs__ne_dec_where(n, m) vsubq_u8(n, m)
#define ambs__ne_add_where(acc, m, u) vaddq_u8(acc, vandq_u8(u, m))
#define ambs__ne_sub8(a, b) vsubq_u8(a, b)
#define ambs__ne_add8(a, b) vaddq_u8(a, b)
#define ambs__ne_allzero(v) (vget_lane_u64(vreinterpret_u64_u8(vorr_u8(vget_low_u8(v), vget_high_u8(v))), 0) == 0)
#define ambs__ne_lo16(v) vmovl_u8(vget_low_u8(v))
#define ambs__ne_hi16(v) vmovl_u8(vget_high_u8(v))
#define ambs__ne_lo32(v) vmovl_u16(vget_low_u16(v))
#define ambs__ne_hi32(v) vmovl_u16(vget_high_u16(v))
#define ambs__ne_zip8_lo(a, b) vreinterpretq_u16_u8(vzipq_u8(a, b).val[0])
#define ambs__ne_zip8_hi(a, b) vreinterpretq_u16_u8(vzipq_u8(a, b).val[1])
#define ambs__ne_table8(p) vld1q_u8((const uint8_t *)(p))
#define ambs__ne_low4(v) vandq_u8(v, vdupq_n_u8(15))
static uint8x16_t ambs__ne_lookup8(uint8x16_t t, uint8x16_t i)
{
#ifdef __aarch64__
    return vqtbl1q_u8(t, i);
#else
    uint8x8x2_t t2;
    t2.val[0] = vget_low_u8(t);
    t2.val[1] = vget_high_u8(t);
    return vcombine_u8(vtbl2_u8(t2, vget_low_u8(i)), vtbl2_u8(t2, vget_high_u8(i)));
#endif
}
#define ambs__ne_pack16(lo, hi) vcombine_u8(vqmovn_u16(lo), vqmovn_u16(hi))
#define ambs__ne_add16(a, b) vaddq_u16(a, b)
#define ambs__ne_sub16(a, b) vsubq_u16(a, b)
#define ambs__ne_mul16(a, b) vmulq_u16(a, b)
#define ambs__ne_adds_u16(a, b) vqaddq_u16(a, b)
#define ambs__ne_subs_u16(a, b) vqsubq_u16(a, b)
#define ambs__ne_and16(a, b) vandq_u16(a, b)
#define ambs__ne_shl16(v, n) vshlq_u16(v, vdupq_n_s16((int16_t)(n)))
#define ambs__ne_shr16(v, n) vshlq_u16(v, vdupq_n_s16((int16_t)-(n)))
#define ambs__ne_sar16(v, n) vreinterpretq_u16_s16(vshlq_s16(vreinterpretq_s16_u16(v), vdupq_n_s16((int16_t)-(n))))
#define ambs__ne_or16(a, b) vorrq_u16(a, b)
#define ambs__ne_sel(m, a, b) vbslq_u8(m, b, a)
typedef uint32x4_t ambs__ne_V32;
#define ambs__ne_splat32(x) vdupq_n_u32((uint32_t)(x))
#define ambs__ne_add32(a, b) vaddq_u32(a, b)
#define ambs__ne_shr32_16(a) vshrq_n_u32(a, 16)
#define ambs__ne_merge_hi16(e, o) vreinterpretq_u16_u32(vsriq_n_u32(o, e, 16))
#define ambs__ne_sub32(a, b) vsubq_u32(a, b)
#define ambs__ne_shr32(v, n) vshlq_u32(v, vdupq_n_s32(-(n)))
#define ambs__ne_mulhi16(a, b) vcombine_u16(vshrn_n_u32(vmull_u16(vget_low_u16(a), vget_low_u16(b)), 16), \
                                            vshrn_n_u32(vmull_u16(vget_high_u16(a), vget_high_u16(b)), 16))
#define ambs__ne_pack32(lo, hi) vcombine_u16(vmovn_u32(lo), vmovn_u32(hi))
#define ambs__ne_mulw_lo(a, b) vmull_u16(vget_low_u16(a), vget_low_u16(b))
#define ambs__ne_mulw_hi(a, b) vmull_u16(vget_high_u16(a), vget_high_u16(b))
#define ambs__ne_zip16_lo(a, b) vzipq_u16(a, b).val[0]
#define ambs__ne_zip16_hi(a, b) vzipq_u16(a, b).val[1]
/* pairwise products summed, as _mm_madd_epi16 (signed 16-bit lanes) */
static uint32x4_t ambs__ne_madd16(uint16x8_t a, uint32x4_t w)
{
    int16x8_t b = vreinterpretq_s16_u32(w);
    int32x4_t lo = vmull_s16(vget_low_s16(vreinterpretq_s16_u16(a)), vget_low_s16(b));
    int32x4_t hi = vmull_s16(vget_high_s16(vreinterpretq_s16_u16(a)), vget_high_s16(b));
    return vreinterpretq_u32_s32(vcombine_s32(vpadd_s32(vget_low_s32(lo), vget_high_s32(lo)),
                                              vpadd_s32(vget_low_s32(hi), vget_high_s32(hi))));
}
#define ambs__ne_load16(p) vld1q_u16((const uint16_t *)(const void *)(p))
/* lane 3 of each 4 (the top of each 64 bits) in all 4 */
static uint16x8_t ambs__ne_alpha16(uint16x8_t v)
{
    uint64x2_t x = vshrq_n_u64(vreinterpretq_u64_u16(v), 48);
    x = vorrq_u64(x, vshlq_n_u64(x, 16));
    return vreinterpretq_u16_u64(vorrq_u64(x, vshlq_n_u64(x, 32)));
}
#define AMBS__ne_TABLE8 1
#define AMBS__ne_TABLE64 0
#ifdef __aarch64__ /* ARMv7's NEON flushes denormal floats to zero: no float ambient kernel there
                      (the blur's division, which meets no denormal, runs on both) */
#define AMBS__ne_F32 1
#define AMBS__ne_DIVF 1
#define ambs__ne_divf(a, b) vdivq_f32(a, b)
#else /* no vector division: the blur's divides by an estimate, and corrects it */
#define AMBS__ne_F32 0
#define AMBS__ne_DIVF 0
/* 1 / a: the estimate (2^-8) and one Newton step, within about 2^-16 */
static float32x4_t ambs__ne_recipf(float32x4_t a)
{
    float32x4_t r = vrecpeq_f32(a);
    return vmulq_f32(r, vrecpsq_f32(a, r));
}
#define ambs__ne_gtf(a, b) vcgtq_f32(a, b)
#endif
typedef float32x4_t ambs__ne_VF;
typedef uint32x4_t ambs__ne_MF;
#define ambs__ne_loadf(p) vld1q_f32(p)
#define ambs__ne_storef(p, v) vst1q_f32(p, v)
#define ambs__ne_splatf(x) vdupq_n_f32(x)
#define ambs__ne_subf(a, b) vsubq_f32(a, b)
#define ambs__ne_mulf(a, b) vmulq_f32(a, b)
#define ambs__ne_minf(a, b) vminq_f32(a, b)
#define ambs__ne_maxf(a, b) vmaxq_f32(a, b)
#define ambs__ne_betweenf(d, lo, hi) vandq_u32(vcltq_f32(d, hi), vcgtq_f32(d, lo))
#define ambs__ne_subf_where(a, m, t) vsubq_f32(a, vreinterpretq_f32_u32(vandq_u32(vreinterpretq_u32_f32(t), m)))
#define ambs__ne_maskf(p) vld1q_u32((const uint32_t *)(const void *)(p))
#define ambs__ne_self(m, a, b) vbslq_f32(m, b, a)
#define ambs__ne_i2f(v) vcvtq_f32_s32(vreinterpretq_s32_u32(v))
#define ambs__ne_f2i(v) vreinterpretq_u32_s32(vcvtq_s32_f32(v))
#define ambs__ne_addf(a, b) vaddq_f32(a, b)
static uint8x16_t ambs__ne_spread(const unsigned char *p)
{
    static const uint8_t lo[8] = {0, 0, 0, 0, 1, 1, 1, 1}, hi[8] = {2, 2, 2, 2, 3, 3, 3, 3};
    uint32_t v;
    uint8x8_t x;
    memcpy(&v, p, 4);
    x = vreinterpret_u8_u32(vdup_n_u32(v));
    return vcombine_u8(vtbl1_u8(x, vld1_u8(lo)), vtbl1_u8(x, vld1_u8(hi)));
}
#endif

#ifdef AMBS__WASM
typedef v128_t ambs__wa_V8;
typedef v128_t ambs__wa_M; /* a lane mask: 255 or 0 */
typedef v128_t ambs__wa_V16;
enum { AMBS__wa_LANES = 16 };
#define AMBS__wa_ATTR
#define AMBS__wa_NAME "wasm-simd128"
#define AMBS__wa_RUNS 1
#define AMBS__wa_F32 1
#define AMBS__wa_DIVF 1
#define AMBS__wa_TABLE8 1
#define AMBS__wa_TABLE64 0
#define AMBS__wa_SUMIX(j) (j)
#define ambs__wa_load(p) wasm_v128_load(p)
#define ambs__wa_store(p, v) wasm_v128_store(p, v)
#define ambs__wa_store16(p, v) wasm_v128_store(p, v)
#define ambs__wa_zero() wasm_i8x16_splat(0)
#define ambs__wa_splat8(x) wasm_i8x16_splat((int8_t)(x))
#define ambs__wa_splat16(x) wasm_i16x8_splat((int16_t)(x))
#define ambs__wa_subs_u8(a, b) wasm_u8x16_sub_sat(a, b)
#define ambs__wa_max_u8(a, b) wasm_u8x16_max(a, b)
#define ambs__wa_min_u8(a, b) wasm_u8x16_min(a, b)
#define ambs__wa_le8(a, b) wasm_u8x16_le(a, b)
#define ambs__wa_dec_where(n, m) wasm_i8x16_sub(n, m)
#define ambs__wa_add_where(acc, m, u) wasm_i8x16_add(acc, wasm_v128_and(u, m))
#define ambs__wa_sub8(a, b) wasm_i8x16_sub(a, b)
#define ambs__wa_add8(a, b) wasm_i8x16_add(a, b)
#define ambs__wa_allzero(v) (!wasm_v128_any_true(v))
#define ambs__wa_lo16(v) wasm_u16x8_extend_low_u8x16(v)
#define ambs__wa_hi16(v) wasm_u16x8_extend_high_u8x16(v)
#define ambs__wa_lo32(v) wasm_u32x4_extend_low_u16x8(v)
#define ambs__wa_hi32(v) wasm_u32x4_extend_high_u16x8(v)
#define ambs__wa_zip8_lo(a, b) wasm_i8x16_shuffle(a, b, 0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23)
#define ambs__wa_zip8_hi(a, b) wasm_i8x16_shuffle(a, b, 8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31)
#define ambs__wa_table8(p) wasm_v128_load(p)
#define ambs__wa_lookup8(t, i) wasm_i8x16_swizzle(t, i)
#define ambs__wa_low4(v) wasm_v128_and(v, wasm_i8x16_splat(15))
#define ambs__wa_pack16(lo, hi) wasm_u8x16_narrow_i16x8(lo, hi)
#define ambs__wa_add16(a, b) wasm_i16x8_add(a, b)
#define ambs__wa_sub16(a, b) wasm_i16x8_sub(a, b)
#define ambs__wa_mul16(a, b) wasm_i16x8_mul(a, b)
#define ambs__wa_adds_u16(a, b) wasm_u16x8_add_sat(a, b)
#define ambs__wa_subs_u16(a, b) wasm_u16x8_sub_sat(a, b)
#define ambs__wa_and16(a, b) wasm_v128_and(a, b)
#define ambs__wa_shl16(v, n) wasm_i16x8_shl(v, (uint32_t)(n))
#define ambs__wa_shr16(v, n) wasm_u16x8_shr(v, (uint32_t)(n))
#define ambs__wa_sar16(v, n) wasm_i16x8_shr(v, (uint32_t)(n))
#define ambs__wa_or16(a, b) wasm_v128_or(a, b)
#define ambs__wa_sel(m, a, b) wasm_v128_bitselect(b, a, m)
typedef v128_t ambs__wa_V32;
#define ambs__wa_splat32(x) wasm_i32x4_splat(x)
#define ambs__wa_add32(a, b) wasm_i32x4_add(a, b)
#define ambs__wa_shr32_16(a) wasm_u32x4_shr(a, 16)
#define ambs__wa_merge_hi16(e, o) wasm_v128_or(wasm_u32x4_shr(e, 16), wasm_v128_and(o, wasm_i32x4_splat((int)0xffff0000u)))
#define ambs__wa_sub32(a, b) wasm_i32x4_sub(a, b)
#define ambs__wa_shr32(v, n) wasm_u32x4_shr(v, (uint32_t)(n))
#define ambs__wa_mulhi16(a, b) wasm_u16x8_narrow_i32x4(wasm_u32x4_shr(wasm_u32x4_extmul_low_u16x8(a, b), 16), \
                                                        wasm_u32x4_shr(wasm_u32x4_extmul_high_u16x8(a, b), 16))
#define ambs__wa_pack32(lo, hi) wasm_u16x8_narrow_i32x4(lo, hi)
#define ambs__wa_mulw_lo(a, b) wasm_u32x4_extmul_low_u16x8(a, b)
#define ambs__wa_mulw_hi(a, b) wasm_u32x4_extmul_high_u16x8(a, b)
#define ambs__wa_zip16_lo(a, b) wasm_i16x8_shuffle(a, b, 0, 8, 1, 9, 2, 10, 3, 11)
#define ambs__wa_zip16_hi(a, b) wasm_i16x8_shuffle(a, b, 4, 12, 5, 13, 6, 14, 7, 15)
#define ambs__wa_madd16(a, b) wasm_i32x4_dot_i16x8(a, b)
#define ambs__wa_load16(p) wasm_v128_load(p)
#define ambs__wa_alpha16(v) wasm_i16x8_shuffle(v, v, 3, 3, 3, 3, 7, 7, 7, 7)
typedef v128_t ambs__wa_VF;
typedef v128_t ambs__wa_MF;
#define ambs__wa_loadf(p) wasm_v128_load(p)
#define ambs__wa_storef(p, v) wasm_v128_store(p, v)
#define ambs__wa_splatf(x) wasm_f32x4_splat(x)
#define ambs__wa_subf(a, b) wasm_f32x4_sub(a, b)
#define ambs__wa_mulf(a, b) wasm_f32x4_mul(a, b)
#define ambs__wa_minf(a, b) wasm_f32x4_min(a, b)
#define ambs__wa_maxf(a, b) wasm_f32x4_max(a, b)
#define ambs__wa_betweenf(d, lo, hi) wasm_v128_and(wasm_f32x4_lt(d, hi), wasm_f32x4_gt(d, lo))
#define ambs__wa_subf_where(a, m, t) wasm_f32x4_sub(a, wasm_v128_and(t, m))
#define ambs__wa_maskf(p) wasm_v128_load(p)
#define ambs__wa_self(m, a, b) wasm_v128_bitselect(b, a, m)
#define ambs__wa_i2f(v) wasm_f32x4_convert_i32x4(v)
#define ambs__wa_f2i(v) wasm_i32x4_trunc_sat_f32x4(v)
#define ambs__wa_addf(a, b) wasm_f32x4_add(a, b)
#define ambs__wa_divf(a, b) wasm_f32x4_div(a, b)
static v128_t ambs__wa_spread(const unsigned char *p)
{
    int v;
    memcpy(&v, p, 4);
    return wasm_i8x16_swizzle(wasm_i32x4_splat(v), wasm_i8x16_make(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3));
}
#endif

/* Where the CPU has AVX2 (asked each call: cheap, and no state of ours). */
#if AMBS__AVX2 == 2
static int ambs__cpu_has_avx2(void)
{
#if defined(_MSC_VER) && !defined(__clang__)
    int info[4];
    __cpuid(info, 1);
    if (!(info[2] & (1 << 27)) || !(info[2] & (1 << 28))) return 0; /* OSXSAVE, AVX */
    if ((_xgetbv(0) & 6) != 6) return 0;                              /* the OS saves YMM */
    __cpuidex(info, 7, 0);
    return (info[1] & (1 << 5)) != 0;
#else
    return __builtin_cpu_supports("avx2");
#endif
}
#endif
/* Where the CPU has AVX-512 F and BW and the OS saves the ZMM state. */
#if AMBS__AVX512 == 2
static int ambs__cpu_has_avx512(void)
{
#if defined(_MSC_VER) && !defined(__clang__)
    int info[4];
    __cpuid(info, 1);
    if (!(info[2] & (1 << 27))) return 0;       /* OSXSAVE: XCR0 can be read */
    if ((_xgetbv(0) & 0xe6) != 0xe6) return 0; /* the OS saves XMM, YMM, opmask, ZMM */
    __cpuidex(info, 7, 0);
    return (info[1] & (1 << 16)) && (info[1] & (1 << 30)); /* AVX512F, AVX512BW */
#else
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
#endif
}
#endif

/* ---- the kernels' names, and the targets ----------------------------------
   Each kernel is written once below, in the block of its pass, as ordinary
   code between "#ifdef AMBS__T" and its #endif, calling the op layer by
   the names listed here (ambs__v_load, ...). At the end of the
   implementation this header includes itself once per target the build
   compiles (AMBSHADOW_HEADER_FILE), with AMBS__T its prefix (s2, a2, a5,
   ne, wa): only the kernels' text is read again, and each ambs__v_NAME
   becomes that target's ambs__<prefix>_NAME, so the kernels of every
   target come out of one text, each a function a debugger steps through
   line by line. Those includes are the one list of targets: each adds its
   kernel table (ambs__kernels) to a chain, best last, and the chain gives
   the run-time choice (ambs__best_kernels) and ambs_cpu_path(). */
#define AMBS__CAT3_(a, b, c) a##b##c
#define AMBS__CAT3(a, b, c) AMBS__CAT3_(a, b, c)
#define AMBS__V(name) AMBS__CAT3(ambs__, AMBS__T, _##name)     /* ambs__s2_name while AMBS__T is s2 */
#define AMBS__VC(name) AMBS__CAT3(AMBS__, AMBS__T, _##name)    /* AMBS__s2_NAME: the target's constants */
#define AMBS__ATTR AMBS__VC(ATTR)
#define AMBS__LANES AMBS__VC(LANES)
#define AMBS__SUMIX AMBS__VC(SUMIX)
#define AMBS__F32 AMBS__VC(F32)
#define AMBS__DIVF AMBS__VC(DIVF)
#define AMBS__TABLE8 AMBS__VC(TABLE8)
#define AMBS__TABLE64 AMBS__VC(TABLE64)
#define ambs__v_V8 AMBS__V(V8)     /* bytes */
#define ambs__v_M AMBS__V(M)       /* a mask of byte lanes */
#define ambs__v_V16 AMBS__V(V16)   /* 16-bit lanes */
#define ambs__v_V32 AMBS__V(V32)   /* 32-bit lanes */
#define ambs__v_VF AMBS__V(VF)     /* floats */
#define ambs__v_MF AMBS__V(MF)     /* a mask of float lanes */
#define ambs__v_load AMBS__V(load)
#define ambs__v_store AMBS__V(store)
#define ambs__v_zero AMBS__V(zero)
#define ambs__v_splat8 AMBS__V(splat8)
#define ambs__v_subs_u8 AMBS__V(subs_u8)
#define ambs__v_max_u8 AMBS__V(max_u8)
#define ambs__v_min_u8 AMBS__V(min_u8)
#define ambs__v_le8 AMBS__V(le8)
#define ambs__v_dec_where AMBS__V(dec_where)
#define ambs__v_add_where AMBS__V(add_where)
#define ambs__v_add8 AMBS__V(add8)
#define ambs__v_sub8 AMBS__V(sub8)
#define ambs__v_allzero AMBS__V(allzero) /* 1 where every byte is 0, else 0 */
#define ambs__v_sel AMBS__V(sel)
#define ambs__v_spread AMBS__V(spread)
#define ambs__v_lo16 AMBS__V(lo16)
/* where AMBS__TABLE8 (a byte table lookup: every target but SSE2): */
#define ambs__v_zip8_lo AMBS__V(zip8_lo) /* 16-bit lanes a | b << 8, in lo16's order */
#define ambs__v_zip8_hi AMBS__V(zip8_hi) /* the same in hi16's */
#define ambs__v_table8 AMBS__V(table8)   /* the 16 bytes at p in every 128-bit lane */
#define ambs__v_lookup8 AMBS__V(lookup8) /* byte i (below 16) of table t, a lane */
#define ambs__v_low4 AMBS__V(low4)       /* each byte's low 4 bits: a lookup8 index */
/* where AMBS__TABLE64 (AVX-512BW): */
#define ambs__v_lookup64_16 AMBS__V(lookup64_16) /* 16-bit entry i (below 64) of t0's 32, then t1's */
#define ambs__v_pairsum8 AMBS__V(pairsum8)       /* 16-bit lanes: each the sum of its two bytes */
#define ambs__v_hi16 AMBS__V(hi16)
#define ambs__v_lo32 AMBS__V(lo32) /* 16-bit lanes widened, in zip16_lo's order */
#define ambs__v_hi32 AMBS__V(hi32) /* and zip16_hi's */
#define ambs__v_pack16 AMBS__V(pack16)
#define ambs__v_load16 AMBS__V(load16)
#define ambs__v_store16 AMBS__V(store16)
#define ambs__v_splat16 AMBS__V(splat16)
#define ambs__v_add16 AMBS__V(add16)
#define ambs__v_sub16 AMBS__V(sub16)
#define ambs__v_mul16 AMBS__V(mul16)
#define ambs__v_mulhi16 AMBS__V(mulhi16)
#define ambs__v_adds_u16 AMBS__V(adds_u16)
#define ambs__v_subs_u16 AMBS__V(subs_u16)
#define ambs__v_and16 AMBS__V(and16)
#define ambs__v_or16 AMBS__V(or16)
#define ambs__v_shl16 AMBS__V(shl16)
#define ambs__v_shr16 AMBS__V(shr16)
#define ambs__v_sar16 AMBS__V(sar16)
#define ambs__v_alpha16 AMBS__V(alpha16)
#define ambs__v_zip16_lo AMBS__V(zip16_lo)
#define ambs__v_zip16_hi AMBS__V(zip16_hi)
#define ambs__v_madd16 AMBS__V(madd16)
#define ambs__v_mulw_lo AMBS__V(mulw_lo)
#define ambs__v_mulw_hi AMBS__V(mulw_hi)
#define ambs__v_splat32 AMBS__V(splat32)
#define ambs__v_add32 AMBS__V(add32)
#define ambs__v_sub32 AMBS__V(sub32)
#define ambs__v_shr32 AMBS__V(shr32)
#define ambs__v_shr32_16 AMBS__V(shr32_16)
#define ambs__v_merge_hi16 AMBS__V(merge_hi16) /* 16-bit lanes: e >> 16 in the even ones, o >> 16 in the odd */
#define ambs__v_pack32 AMBS__V(pack32)
#define ambs__v_loadf AMBS__V(loadf)
#define ambs__v_storef AMBS__V(storef)
#define ambs__v_maskf AMBS__V(maskf)
#define ambs__v_splatf AMBS__V(splatf)
#define ambs__v_addf AMBS__V(addf)
#define ambs__v_subf AMBS__V(subf)
#define ambs__v_mulf AMBS__V(mulf)
#define ambs__v_minf AMBS__V(minf)
#define ambs__v_maxf AMBS__V(maxf)
#define ambs__v_divf AMBS__V(divf)
#define ambs__v_recipf AMBS__V(recipf)
#define ambs__v_gtf AMBS__V(gtf)
#define ambs__v_betweenf AMBS__V(betweenf)
#define ambs__v_subf_where AMBS__V(subf_where)
#define ambs__v_self AMBS__V(self)
#define ambs__v_i2f AMBS__V(i2f)
#define ambs__v_f2i AMBS__V(f2i)

/* A forced inline: a kernel's body made twice with a constant argument
   (plain and interleaved) folds that constant away in each. */
#if defined(_MSC_VER) && !defined(__clang__)
#define AMBS__INLINE __forceinline
#elif defined(__GNUC__) || defined(__clang__)
#define AMBS__INLINE inline __attribute__((always_inline))
#else
#define AMBS__INLINE inline
#endif

/* One target's kernels; below: the next best target the build compiled
   (NULL at the last), so that the run-time choice walks from the best. */
struct ambs__amb_k;
struct ambs__f32_k;
struct ambs__blur_k;
struct ambs__comp_k;
typedef struct ambs__kernels {
    const char *path;  /* what ambs_cpu_path() says */
    int (*runs)(void); /* this CPU runs it */
    int (*ambient_span)(const struct ambs__amb_k *k, const unsigned char *depth, ptrdiff_t row, int x, int x1,
                        unsigned char *dst);
    int (*ambient_span_il)(const struct ambs__amb_k *k, const unsigned char *depth, ptrdiff_t row, int x, int x1,
                           unsigned char *dst);
    int (*ambient_span_flip)(const struct ambs__amb_k *k, const unsigned char *depth, ptrdiff_t row, int x,
                             int x1, unsigned char *dst);
    int (*ambient_f32_span)(const struct ambs__f32_k *k, const float *row, int x, int x1, float *dst); /* or NULL */
    int (*level_map)(const unsigned char *steps, unsigned char *p, int n); /* or NULL */
    int (*blur_span)(const struct ambs__blur_k *k, const unsigned char *first, int x, int x1, unsigned char *out,
                     const unsigned char *dfirst);
    int (*composite_span)(const struct ambs__comp_k *k, const unsigned char *rgba, const unsigned char *amb, int x,
                          int x1, unsigned char *out);
    int (*unshaded)(const unsigned char *p, int n);
    const struct ambs__kernels *below;
} ambs__kernels;

/* The best kernels this build compiled that this CPU runs; NULL: none
   (AMBSHADOW_NO_SIMD, or no vector target), the scalar paths only. */
static const ambs__kernels *ambs__best_kernels(void);

/* ==========================================================================
   [2] SPRITES: the colour + depth pass
   Inside: the sprite checks, the cell a sprite draws (sheets, flips) and
   ambs_draw_sprites (scalar: the reference is the pass).
   GLSL: AMBS_GL_VS_SPRITE, AMBS_GL_FS_SPRITE_DEPTH, AMBS_GL_FS_SPRITE_COLOUR_DEPTH,
   AMBS_GL_FS_GAME_SPRITE; GL driver: ambs_gl_draw_sprites (block [10]).
   Tests: tests/cpu/sprites.c; GL == CPU: tests/test_gl.c (test_sprite_sheets).
   ========================================================================== */

/* The cell a sprite draws: its source rectangle in the image (0 size:
   all of it). */
static void ambs__sprite_cell(const ambs_sprite *s, int cell[4])
{
    cell[0] = s->src_x;
    cell[1] = s->src_y;
    cell[2] = s->src_width ? s->src_width : s->width;
    cell[3] = s->src_height ? s->src_height : s->height;
}

/* Both paths: a cell inside the image, flip bits only. */
static ambs_result ambs__check_sprite_cell(const ambs_sprite *s)
{
    int cell[4];
    if (s->width <= 0 || s->height <= 0 || s->src_width < 0 || s->src_height < 0 || (s->flip & ~3)) return AMBS_ERR_BAD_SPRITE;
    ambs__sprite_cell(s, cell);
    return cell[0] < 0 || cell[1] < 0 || cell[2] <= 0 || cell[3] <= 0 || cell[0] > s->width - cell[2] ||
                   cell[1] > s->height - cell[3]
               ? AMBS_ERR_BAD_SPRITE : AMBS_OK;
}

/* A CPU sprite: pixels, a cell inside its image, a valid image; its stride in bytes into *stride */
static ambs_result ambs__check_sprite(const ambs_sprite *s, size_t *stride)
{
    if (!s->rgba || ambs__check_sprite_cell(s) != AMBS_OK) return AMBS_ERR_BAD_SPRITE;
    return ambs__check_image(s->rgba, s->width, s->height, s->stride, 4, 1, stride) == AMBS_OK
               ? AMBS_OK : AMBS_ERR_BAD_SPRITE;
}

/* The part of a sprite on a width x height screen, [x0, x1) x [y0, y1);
   0 if none. In long long: x + width may not fit an int for a far-off
   sprite. Both paths clip with this. */
static int ambs__clip_sprite(const ambs_sprite *s, int width, int height, int *x0, int *y0, int *x1,
                             int *y1)
{
    int cell[4];
    long long r, b;
    ambs__sprite_cell(s, cell);
    r = (long long)s->x + cell[2];
    b = (long long)s->y + cell[3];
    *x0 = s->x < 0 ? 0 : s->x;
    *y0 = s->y < 0 ? 0 : s->y;
    *x1 = (int)(r > width ? width : r);
    *y1 = (int)(b > height ? height : b);
    return *x0 < *x1 && *y0 < *y1;
}

static void ambs__draw_sprite(unsigned char *colour, size_t cs, unsigned char *depth,
                              size_t ds, int width, int height, const ambs_sprite *s)
{
    size_t ss = s->stride ? (size_t)s->stride : (size_t)s->width * 4;
    int x0, y0, x1, y1, x, y, cell[4];
    if (!ambs__clip_sprite(s, width, height, &x0, &y0, &x1, &y1)) return;
    ambs__sprite_cell(s, cell);
    for (y = y0; y < y1; ++y) {
        long long ly = (long long)y - s->y; /* the cell's row on screen, then in the image */
        const unsigned char *src = s->rgba + (size_t)(cell[1] + (s->flip & AMBS_FLIP_Y ? cell[3] - 1 - ly : ly)) * ss;
        for (x = x0; x < x1; ++x) {
            long long lx = (long long)x - s->x;
            const unsigned char *p = src + (size_t)(cell[0] + (s->flip & AMBS_FLIP_X ? cell[2] - 1 - lx : lx)) * 4;
            int a = p[3];
            if (colour) {
                unsigned char *q = colour + (size_t)y * cs + (size_t)x * 4;
                int c;
                for (c = 0; c < 3; ++c)
                    q[c] = (unsigned char)ambs__div255(p[c] * a + q[c] * (255 - a));
                q[3] = (unsigned char)(a + ambs__div255(q[3] * (255 - a)));
            }
            if (depth && a >= 128) depth[(size_t)y * ds + (size_t)x] = s->depth;
        }
    }
}

static ambs_result ambs__draw_sprites(
    unsigned char *colour, int colour_stride,
    unsigned char *depth, int depth_stride,
    int width, int height, const ambs_sprite *sprites, int count)
{
    size_t cs = 0, ds = 0;
    ambs_result r;
    int i;
    if (!colour && !depth) return AMBS_ERR_NULL_POINTER;
    if (count < 0) return AMBS_ERR_BAD_SPRITE;
    if (count > 0 && !sprites) return AMBS_ERR_NULL_POINTER;
    if (colour &&
        (r = ambs__check_image(colour, width, height, colour_stride, 4, 1, &cs)) != AMBS_OK)
        return r;
    if (depth &&
        (r = ambs__check_image(depth, width, height, depth_stride, 1, 1, &ds)) != AMBS_OK)
        return r;
    if (colour && depth && ambs__overlap(colour, cs, 4, depth, ds, 1, width, height))
        return AMBS_ERR_OVERLAP;
    /* the sprites themselves must not lie in a target: drawing one would
       rewrite the next one's fields */
    if ((colour && ambs__overlaps_image(sprites, (size_t)count * sizeof *sprites, colour, cs, 4, width, height)) ||
        (depth && ambs__overlaps_image(sprites, (size_t)count * sizeof *sprites, depth, ds, 1, width, height)))
        return AMBS_ERR_OVERLAP;
    for (i = 0; i < count; ++i) {
        const ambs_sprite *s = &sprites[i];
        const size_t sw = (size_t)s->width * 4;
        size_t ss;
        if ((r = ambs__check_sprite(s, &ss)) != AMBS_OK) return r;
        /* a sprite read from the target it draws into would read what this
           call has already drawn: refused, as every other call's overlap
           (the whole image, whatever cell it draws) */
        if ((colour && ambs__overlap_rows(s->rgba, ss, sw, s->height, colour, cs, (size_t)width * 4, height)) ||
            (depth && ambs__overlap_rows(s->rgba, ss, sw, s->height, depth, ds, (size_t)width, height)))
            return AMBS_ERR_OVERLAP;
    }
    for (i = 0; i < count; ++i)
        ambs__draw_sprite(colour, cs, depth, ds, width, height, &sprites[i]);
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_draw_sprites(
    const ambs_sprite *sprites, int count, ambs_image colour, ambs_image depth)
{
    const ambs_image size = colour.pixels ? colour : depth; /* either may be skipped */
    if (!ambs__image_fits(depth, colour, 0)) return AMBS_ERR_BAD_SIZE;
    return ambs__draw_sprites((unsigned char *)colour.pixels, colour.stride, (unsigned char *)depth.pixels,
        depth.stride, size.width, size.height, sprites, count);
}

/* ==========================================================================
   [3] AMBIENT, 8-BIT: the model of manual section 8
   Inside: the parameters and their checks, the layer table, the plan
   (ambs_ambient_plan_init), the reference (ambs__ambient_u8_pixel,
   ambs_ambient_u8_reference_rows), the fast path's state and finish
   (ambs__amb_k), the kernel (ambs__v_ambient_span, once per target), the
   driver (ambs__amb_sweep, one down a map's rows, kept across the fused
   call's bands: ambs__ambient_rows, ambs_ambient_u8_rows, ambs_ambient_u8).
   GLSL: AMBS_GL_FS_AMBIENT_U8; GL driver: ambs__gl_ambient_pass (block [10]).
   Tests: tests/cpu/ambient.c, layers.c, hard.c; GL == CPU: tests/test_gl.c.
   ========================================================================== */

/* ---- the parameters, the plan and the reference ------------------------- */

AMBSHADOW_DEF ambs_ambient_params ambs_ambient_default(void)
{
    ambs_ambient_params p;
    p.sample_count = AMBS_SEED_SAMPLE_COUNT;
    p.samples = NULL;
    p.spread_x = 5.6f;
    p.spread_y = 4.2f;
    p.offset_x = 0.8f;
    p.offset_y = -1.8f;
    p.threshold = 0.01f;
    p.cutoff = 0.08f;
    p.layer_spacing = AMBS_SEED_LAYER_SPACING;
    p.interleave = 0;
    p.half_resolution = 0;
    p.layers = NULL;
    p.layer_count = 0;
    return p;
}

AMBSHADOW_DEF ambs_ambient_params ambs_ambient_seed_shader(int width, int height)
{
    ambs_ambient_params p = ambs_ambient_default();
    p.spread_x = 0.007f * (float)width;
    p.spread_y = 0.007f * (float)height;
    p.offset_x = 0.001f * (float)width;
    p.offset_y = -0.003f * (float)height;
    return p;
}

static ambs_result ambs__check_shift(float v, ambs_result err)
{
    if (!ambs__finite(v)) return AMBS_ERR_NOT_FINITE;
    return (v > AMBS_MAX_SHIFT || v < -AMBS_MAX_SHIFT) ? err : AMBS_OK;
}

/* A layer table: 1..AMBS_MAX_LAYERS levels, strictly increasing. */
static int ambs__layers_ok(const unsigned char *layers, int count)
{
    int i;
    if (count < 1 || count > AMBS_MAX_LAYERS) return 0;
    for (i = 1; i < count; ++i)
        if (layers[i] <= layers[i - 1]) return 0;
    return 1;
}

static ambs_result ambs__check_ambient_params(const ambs_ambient_params *p)
{
    const float *s = p->samples ? p->samples : ambs__seed_samples;
    int max = p->samples ? AMBS_MAX_SAMPLES : AMBS_SEED_SAMPLE_COUNT;
    ambs_result r;
    int i, points;
    if (p->interleave != 0 && p->interleave != 1) return AMBS_ERR_BAD_ARGUMENT;
    if (p->half_resolution != 0 && p->half_resolution != 1) return AMBS_ERR_BAD_ARGUMENT;
    if (p->interleave) max /= 4;
    if (p->sample_count < 1 || p->sample_count > max) return AMBS_ERR_BAD_SAMPLE_COUNT;
    points = p->sample_count * (p->interleave ? 4 : 1);
    for (i = 0; i < 2 * points; ++i) {
        if (!ambs__finite(s[i])) return AMBS_ERR_NOT_FINITE;
        if (s[i] < -1.0f || s[i] > 1.0f) return AMBS_ERR_BAD_SAMPLES;
    }
    if ((r = ambs__check_shift(p->spread_x, AMBS_ERR_BAD_SPREAD)) != AMBS_OK) return r;
    if ((r = ambs__check_shift(p->spread_y, AMBS_ERR_BAD_SPREAD)) != AMBS_OK) return r;
    if (p->spread_x < 0.0f || p->spread_y < 0.0f) return AMBS_ERR_BAD_SPREAD;
    if ((r = ambs__check_shift(p->offset_x, AMBS_ERR_BAD_OFFSET)) != AMBS_OK) return r;
    if ((r = ambs__check_shift(p->offset_y, AMBS_ERR_BAD_OFFSET)) != AMBS_OK) return r;
    if (!ambs__finite(p->threshold) || !ambs__finite(p->cutoff)) return AMBS_ERR_NOT_FINITE;
    if (p->threshold < 0.0f || p->threshold >= 1.0f) return AMBS_ERR_BAD_THRESHOLD;
    if (p->cutoff <= p->threshold || p->cutoff > 1.0f) return AMBS_ERR_BAD_CUTOFF;
    if (p->layer_spacing < 0 || p->layer_spacing > 255) return AMBS_ERR_BAD_LAYER_SPACING;
    if (p->layers || p->layer_count) {
        if (!p->layers) return AMBS_ERR_NULL_POINTER;
        if (!ambs__layers_ok(p->layers, p->layer_count)) return AMBS_ERR_BAD_LAYERS;
        if (p->layer_spacing != 0 && p->layer_spacing != AMBS_SEED_LAYER_SPACING) return AMBS_ERR_BAD_LAYERS;
    }
    return AMBS_OK;
}

static ambs_result ambs__depth_layers(const unsigned char *depth, int width, int height, int stride,
                                            unsigned char levels[256], int *count, int *spacing)
{
    unsigned char seen[256];
    size_t ds;
    ambs_result r;
    int x, y, n = 0, gap = 0, d;
    if (!levels || !count) return AMBS_ERR_NULL_POINTER;
    if ((r = ambs__check_image(depth, width, height, stride, 1, 1, &ds)) != AMBS_OK) return r;
    memset(seen, 0, sizeof seen);
    for (y = 0; y < height; ++y)
        for (x = 0; x < width; ++x) seen[depth[(size_t)y * ds + (size_t)x]] = 1;
    for (d = 0; d < 256; ++d)
        if (seen[d]) levels[n++] = (unsigned char)d;
    for (d = 1; d < n; ++d) { /* evenly spaced: every gap the first one */
        int g = levels[d] - levels[d - 1];
        gap = d == 1 ? g : gap == g ? gap : -1;
    }
    *count = n;
    if (spacing) *spacing = gap > 0 ? gap : 0;
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_depth_layers(
    ambs_image depth, unsigned char levels[256], int *count, int *spacing)
{
    return ambs__depth_layers(
        (const unsigned char *)depth.pixels, depth.width, depth.height, depth.stride, levels, count, spacing);
}

static int ambs__round_offset(float offset, float s, float spread)
{
    return (int)floor((double)offset + (double)s * (double)spread + 0.5);
}

/* The levels the passes compare, for each depth level d: d itself without
   a table (count 0); with one, layer i's level is 4 i and a level between
   layers i and i + 1 is 4 i + round(4 (d - L_i) / (L_{i+1} - L_i)), half up
   (exact integers); below the first layer 0, above the last 4 (count - 1). */
static void ambs__level_table(const unsigned char *layers, int count, unsigned char level_of[256])
{
    int d, i = 0;
    for (d = 0; d < 256; ++d) {
        if (!count) {
            level_of[d] = (unsigned char)d;
            continue;
        }
        while (i + 1 < count && d >= layers[i + 1]) ++i;
        if (d <= layers[0]) level_of[d] = 0;
        else if (i + 1 >= count) level_of[d] = (unsigned char)(4 * (count - 1));
        else {
            int gap = layers[i + 1] - layers[i];
            level_of[d] = (unsigned char)(4 * i + (4 * (d - layers[i]) + gap / 2) / gap);
        }
    }
}

/* The plan's derived fields, from its threshold, cutoff, layer_spacing,
   count and layer table (into out, which may be plan itself). float * 255 * S / 4 is exact
   in double (24 + 8 + 8 bits, a power of two), so the levels are the exact
   integer bounds of threshold*255 < L*4/S < cutoff*255; no level
   difference exceeds 255. */
static void ambs__plan_derive(const ambs_ambient_plan *plan, ambs_ambient_plan *out)
{
    int spacing = plan->layer_spacing;
    out->level_min = (int)floor((double)plan->threshold * 255.0 * spacing / 4.0) + 1;
    out->level_max = (int)ceil((double)plan->cutoff * 255.0 * spacing / 4.0) - 1;
    if (out->level_max > 255) out->level_max = 255;
    out->cutoff_q = (int)floor((double)plan->cutoff * 255.0 * 256.0 + 0.5);
    out->depth_scale = (float)(4.0 / spacing);
    out->tap_weight = (float)(16.0 / plan->count);
    ambs__level_table(plan->layers, plan->layer_count, out->level_of);
}

AMBSHADOW_DEF ambs_result ambs_ambient_plan_init(ambs_ambient_plan *plan,
                                                 const ambs_ambient_params *params)
{
    const float *s;
    unsigned char layers[AMBS_MAX_LAYERS]; /* params->layers may be this plan's own, which the memset clears */
    ambs_result r;
    float scale;
    int i, subsets, n;
    if (!plan || !params) return AMBS_ERR_NULL_POINTER;
    if ((r = ambs__check_ambient_params(params)) != AMBS_OK) return r;
    s = params->samples ? params->samples : ambs__seed_samples;
    if (params->layers) memcpy(layers, params->layers, (size_t)params->layer_count);
    memset(plan, 0, sizeof *plan);
    n = plan->count = params->sample_count;
    plan->interleave = params->interleave;
    plan->half_resolution = params->half_resolution;
    subsets = plan->interleave ? 4 : 1;
    scale = plan->half_resolution ? 0.5f : 1.0f; /* exact: a power of two */
    for (i = 0; i < n * subsets; ++i) { /* point i is tap i / subsets of subset i % subsets */
        int at = (i % subsets) * n + i / subsets;
        plan->dx[at] = ambs__round_offset(params->offset_x * scale, s[2 * i], params->spread_x * scale);
        plan->dy[at] = ambs__round_offset(params->offset_y * scale, s[2 * i + 1], params->spread_y * scale);
    }
    plan->layer_spacing = params->layer_spacing ? params->layer_spacing : AMBS_SEED_LAYER_SPACING;
    if (params->layers) { /* layer i is the seed's level 4 i: the seed's spacing */
        plan->layer_count = params->layer_count;
        memcpy(plan->layers, layers, (size_t)params->layer_count);
        plan->layer_spacing = AMBS_SEED_LAYER_SPACING;
    }
    plan->threshold = params->threshold;
    plan->cutoff = params->cutoff;
    ambs__plan_derive(plan, plan);
    return AMBS_OK;
}

/* A plan is the caller's struct (the manual's section 7 states its rules):
   count, interleave and half_resolution as plan_init allows them, offsets
   within reach, threshold, cutoff and layer_spacing in their parameters'
   ranges, and every derived field exactly what plan_init derives from them
   (so every path, scalar, vector and GL, reads one consistent plan). */
static ambs_result ambs__check_plan(const ambs_ambient_plan *plan)
{
    const int reach = 2 * (int)AMBS_MAX_SHIFT + 1;
    ambs_ambient_plan derived;
    int i;
    if (!plan) return AMBS_ERR_NULL_POINTER;
    if ((plan->interleave != 0 && plan->interleave != 1) ||
        (plan->half_resolution != 0 && plan->half_resolution != 1))
        return AMBS_ERR_BAD_ARGUMENT;
    if (plan->count < 1 || plan->count > AMBS_MAX_SAMPLES / (plan->interleave ? 4 : 1)) /* no overflow */
        return AMBS_ERR_BAD_SAMPLE_COUNT;
    for (i = 0; i < plan->count * (plan->interleave ? 4 : 1); ++i)
        if (plan->dx[i] < -reach || plan->dx[i] > reach || plan->dy[i] < -reach || plan->dy[i] > reach)
            return AMBS_ERR_BAD_OFFSET;
    if (!ambs__finite(plan->threshold) || !ambs__finite(plan->cutoff)) return AMBS_ERR_NOT_FINITE;
    if (plan->threshold < 0.0f || plan->threshold >= 1.0f) return AMBS_ERR_BAD_THRESHOLD;
    if (plan->cutoff <= plan->threshold || plan->cutoff > 1.0f) return AMBS_ERR_BAD_CUTOFF;
    if (plan->layer_spacing < 1 || plan->layer_spacing > 255) return AMBS_ERR_BAD_LAYER_SPACING;
    if (plan->layer_count && (!ambs__layers_ok(plan->layers, plan->layer_count) ||
                              plan->layer_spacing != AMBS_SEED_LAYER_SPACING))
        return AMBS_ERR_BAD_LAYERS;
    for (i = plan->layer_count; i < AMBS_MAX_LAYERS; ++i) /* origins of layers the plan does not have */
        if (plan->layer_pattern_x[i] || plan->layer_pattern_y[i]) return AMBS_ERR_BAD_PLAN;
    ambs__plan_derive(plan, &derived);
    if (plan->level_min != derived.level_min || plan->level_max != derived.level_max ||
        plan->cutoff_q != derived.cutoff_q || !(plan->depth_scale == derived.depth_scale) ||
        !(plan->tap_weight == derived.tap_weight) || memcmp(plan->level_of, derived.level_of, 256) != 0)
        return AMBS_ERR_BAD_PLAN;
    return AMBS_OK;
}

/* Section 8's finish: n casting samples whose level differences sum to
   lsum. lsum * 1024 / S is the sum of the differences in the seed's
   1/256 levels, rounded once (no tie for odd S; half up for even S); the
   sum of N taps weighs 16 / N, rounded once more, to the nearest level. */
static int ambs__ambient_from_sums(const ambs_ambient_plan *plan, int n, int lsum)
{
    int seed_q = (1024 * lsum + plan->layer_spacing / 2) / plan->layer_spacing;
    int a = 255 * 256 * plan->count - 16 * (n * plan->cutoff_q - seed_q);
    if (a < 0) a = 0;
    return (a + 128 * plan->count) / (256 * plan->count);
}

/* The listed layer a depth of twice_level / 2 levels belongs to: the
   nearest (a tie: the nearer the viewer); 0 without a table. In floats
   for the float path (exact: the sums are small integers and halves). */
static int ambs__layer_of(const ambs_ambient_plan *plan, float twice_level)
{
    int i, layer = 0;
    for (i = 1; i < plan->layer_count; ++i)
        layer += twice_level >= (float)plan->layers[i - 1] + (float)plan->layers[i];
    return layer;
}

/* The first of pixel (x, y)'s taps in the plan's offsets, the pixel being
   of layer `layer` (its pattern origin; 0 without a table). */
static int ambs__subset(const ambs_ambient_plan *plan, int x, int y, int layer)
{
    if (!plan->interleave) return 0;
    return plan->count *
           (int)((((unsigned)x + (unsigned)plan->pattern_x + (unsigned)plan->layer_pattern_x[layer]) & 1u) +
                 2u * (((unsigned)y + (unsigned)plan->pattern_y + (unsigned)plan->layer_pattern_y[layer]) & 1u));
}

static int ambs__ambient_u8_pixel(const ambs_ambient_plan *plan, const unsigned char *depth,
                                  size_t stride, int width, int height, int x, int y)
{
    const int d = depth[(size_t)y * stride + (size_t)x], base = plan->level_of[d];
    int n = 0, lsum = 0, i, first = ambs__subset(plan, x, y, ambs__layer_of(plan, 2.0f * (float)d));
    for (i = first; i < first + plan->count; ++i) {
        int sx = ambs__clamp(x + plan->dx[i], 0, width - 1);
        int sy = ambs__clamp(y + plan->dy[i], 0, height - 1);
        int level = plan->level_of[depth[(size_t)sy * stride + (size_t)sx]] - base;
        if (level >= plan->level_min && level <= plan->level_max) {
            ++n;
            lsum += level;
        }
    }
    return ambs__ambient_from_sums(plan, n, lsum);
}

static ambs_result ambs__check_ambient_u8(const ambs_ambient_plan *plan,
    const unsigned char *depth, int width, int height, int depth_stride,
    unsigned char *out, int out_stride, int y0, int y1, size_t *ds, size_t *os)
{
    ambs_result r;
    if ((r = ambs__check_plan(plan)) != AMBS_OK) return r;
    if ((r = ambs__check_image(depth, width, height, depth_stride, 1, 1, ds)) != AMBS_OK) return r;
    if ((r = ambs__check_image(out, width, height, out_stride, 1, 1, os)) != AMBS_OK) return r;
    if ((r = ambs__check_rows(height, y0, y1)) != AMBS_OK) return r;
    if (ambs__overlap(depth, *ds, 1, out, *os, 1, width, height)) return AMBS_ERR_OVERLAP;
    return AMBS_OK;
}

static ambs_result ambs__ambient_u8_reference_rows(const ambs_ambient_plan *plan,
    const unsigned char *depth, int width, int height, int depth_stride,
    unsigned char *out, int out_stride, int y0, int y1)
{
    ambs_ambient_plan own;
    size_t ds, os;
    int x, y;
    ambs_result r;
    if (!plan) return AMBS_ERR_NULL_POINTER;
    own = *plan; /* the call's own copy: an output may hold the caller's struct */
    plan = &own;
    r = ambs__check_ambient_u8(plan, depth, width, height, depth_stride, out, out_stride, y0, y1, &ds, &os);
    if (r != AMBS_OK) return r;
    for (y = y0; y < y1; ++y)
        for (x = 0; x < width; ++x)
            out[(size_t)y * os + (size_t)x] =
                (unsigned char)ambs__ambient_u8_pixel(plan, depth, ds, width, height, x, y);
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_ambient_u8_reference_rows(
    const ambs_ambient_plan *plan, ambs_image depth, ambs_image out, int y0, int y1)
{
    if (!ambs__image_fits(out, depth, 0))
        return AMBS_ERR_BAD_SIZE;
    return ambs__ambient_u8_reference_rows(plan, (const unsigned char *)depth.pixels, depth.width, depth.height,
        depth.stride, (unsigned char *)out.pixels, out.stride, y0, y1);
}

/* ---- the fast 8-bit ambient path ------------------------------------------
   The same integers as the reference, regrouped. A pixel's samples are
   fixed offsets from it; row by row, each sample's row is clamped once
   (offs[i] is where sample i's row starts, plus dx), so every row runs the
   vector kernel and only the few columns within reach of the left and
   right edges take the reference pixel. In byte lanes: L = v - b
   saturating (a caster is nearer, so L > 0 is all that can cast; 0 never
   does, level_min >= 1); u = L - level_min wrapping, and L casts iff
   u <= level_max - level_min (L = 0 wraps above it: level_max < 256); the
   count in bytes (<= 64); the u of up to 255 / (level_max - level_min)
   samples summed in bytes, then widened to 16 bits, and the level sum
   SL = SUM u + n * level_min (<= 64 * 255). A row's last block overlaps
   the one before it (recomputing a few pixels from the same input), so a
   span of at least one block needs no scalar tail.

   Flat blocks (regions that cast nothing on themselves: a 2D scene's sky
   and the insides of its layers): where no sample of any pixel of a block
   is nearer than its base by
   level_min or more (max over the samples, minus the base, saturating),
   nothing casts and the block is 255, exactly. The test costs a max a
   sample; after a block that was not flat it is tried every 8th block.

   The finish in 16 bits, for a layer spacing S = 2^s (the default 4 and
   every power of two): D = SL << k with k = 10 - s, split D = 256 Dh + Dl,
   cutoff_q = 256 ch + cl; then section 8's
       (max(0, 65280 - (n cutoff_q - D)) + 128) >> 8
     = min(255, max(0, 255 + Dh - n ch + floor((128 + Dl - n cl) / 256)))
   N taps that divide 16 count 16 / N times (n and SL shifted). Other N
   whose 16 N is 2^j or 3 * 2^j finish in 32 bits: with v = n cutoff_q - D,
   section 8's floor((max(0, 65280 N - 16 v) + 128 N) / (256 N)) is
       clamp(floor((4088 N - v) / (16 N)), 0, 255)
   computed as floor((65536 N + 4088 N - v) >> j [/ 3]) - 4096, saturating:
   the 65536 N keeps it positive, and y / 3 = (y 21846) >> 16 exactly for
   y < 2^15.
   exactly (65408 = 255 * 256 + 128; the floor's argument fits in 16 bits
   signed). Other spacings store n and SL and finish in scalar code with
   an exact reciprocal (ambs__div_exact). */
typedef struct ambs__amb_k {
    int count, level_min, level_max;
    int chunk;                                       /* samples a byte sum holds */
    int pow2, up, down, low_shift, low_mask, cl, ch; /* the 16-bit finish    */
    int wshift;                                      /* 16 / N = 2^wshift    */
    int wide, wide_shift, wide_div3;                 /* the 32-bit finish    */
    uint64_t recip, recip_n;                         /* 2^40/S + 1, 2^40/(256 N) + 1 */
    const ambs_ambient_plan *plan;
    ptrdiff_t off[AMBS_MAX_SAMPLES];                 /* this row's samples  */
    ptrdiff_t off2[AMBS_MAX_SAMPLES];                /* interleaved: those of
                                                        the odd columns    */
    int odd;                                         /* (x + pattern_x) & 1 at x = 0 */
    unsigned char alt[2][64];                        /* lanes taking off2, by
                                                        a block's parity   */
    /* Interleaved with per-layer origins (a layer table's tiles): own, the
       row's own depths (NULL: no origin flips any pixel); flips, by depth,
       whether its layer's origin flips the column parity (bit 0) or the
       row's (bit 1); the same as ranges of depths (flip_lo[a] ..
       flip_lo[a] + flip_span[a], axis a: 0 columns, 1 rows) for the
       kernel; offy, offy2: off, off2 of the other row parity. */
    const unsigned char *own, *flips;
    int flip_ranges[2];
    unsigned char flip_lo[2][AMBS_MAX_LAYERS], flip_span[2][AMBS_MAX_LAYERS];
    ptrdiff_t offy[AMBS_MAX_SAMPLES], offy2[AMBS_MAX_SAMPLES];
    /* Row after row over the same columns (the driver's interior; else
       NULL): each block's run of rows whose columns within the taps' reach
       (dx_min..dx_max, dy_min..dy_max) hold one depth. A block whose whole
       reach holds one depth casts nothing (level_min >= 1), known from the
       one new row's loads instead of its taps' (90% of the scene's blocks
       that cast nothing). */
    struct ambs__amb_runs *runs;
    int dx_min, dx_max, dy_min, dy_max;
} ambs__amb_k;

enum { AMBS__AMB_RUNS = 512, AMBS__AMB_RUN_ROWS = 64 };
typedef struct ambs__amb_runs {
    int row;                             /* the row the kernel shades         */
    ptrdiff_t win[AMBS__AMB_RUN_ROWS];   /* row + dy_min + i, clamped, from it */
    int first[AMBS__AMB_RUNS], last[AMBS__AMB_RUNS]; /* the run; its last row */
    unsigned char value[AMBS__AMB_RUNS]; /* the depth it holds                */
    int blocks, covered;                 /* the row's blocks; every one's run
                                            covered its reach (none cast)   */
    unsigned char flat[AMBS__AMB_RUNS];  /* the row before found it flat (its
                                            run or its taps), or the first
                                            row: a run is kept only there, so
                                            shaded regions (random depth) pay
                                            nothing                         */
} ambs__amb_runs;

static void ambs__amb_k_init(ambs__amb_k *k, const ambs_ambient_plan *plan)
{
    int s = 0, kk;
    while ((1 << s) < plan->layer_spacing) ++s;
    k->plan = plan;
    /* With a wide spacing level_min can pass 255: then nothing casts, and
       the byte compares must not see it truncated. */
    k->count = plan->level_min > 255 || plan->level_min > plan->level_max ? 0 : plan->count;
    k->level_min = plan->level_min;
    k->level_max = plan->level_max;
    /* u = L - level_min is at most level_max - level_min where it casts, so
       that many samples' u sum in a byte before they are widened */
    k->chunk = plan->level_max > plan->level_min ? 255 / (plan->level_max - plan->level_min) : AMBS_MAX_SAMPLES;
    /* the 16-bit finish takes N | 16 taps as 16 / N times their n and SL */
    for (k->wshift = 0; (plan->count << k->wshift) < 16; ++k->wshift) {}
    k->pow2 = (1 << s) == plan->layer_spacing && (plan->count << k->wshift) == 16;
    /* else, S = 2^s and 16 N = 2^j or 3 * 2^j (N = 12, 24, 32, 48, 64 ...):
       the 32-bit finish */
    k->wide_div3 = plan->count % 3 == 0;
    for (k->wide_shift = 0; (1 << k->wide_shift) * (k->wide_div3 ? 3 : 1) < 16 * plan->count; ++k->wide_shift) {}
    k->wide = !k->pow2 && (1 << s) == plan->layer_spacing &&
              (1 << k->wide_shift) * (k->wide_div3 ? 3 : 1) == 16 * plan->count;
    kk = 10 - s;
    k->up = kk >= 8 ? kk - 8 : 0;
    k->down = kk < 8 ? 8 - kk : 0;
    k->low_shift = kk < 8 ? kk : 0;
    k->low_mask = kk < 8 ? 255 : 0;
    k->cl = plan->cutoff_q & 255;
    k->ch = plan->cutoff_q >> 8;
    k->recip = ((uint64_t)1 << 40) / (uint64_t)plan->layer_spacing + 1;
    k->recip_n = ((uint64_t)1 << 40) / (uint64_t)(256 * plan->count) + 1;
    k->odd = (int)((unsigned)plan->pattern_x & 1u);
    for (kk = 0; kk < 64; ++kk) {
        k->alt[0][kk] = (unsigned char)(kk & 1 ? 255 : 0);
        k->alt[1][kk] = (unsigned char)(kk & 1 ? 0 : 255);
    }
    k->own = k->flips = NULL;
    k->flip_ranges[0] = k->flip_ranges[1] = 0;
    k->runs = NULL;
    k->dx_min = k->dx_max = k->dy_min = k->dy_max = 0;
}

/* floor((1024 SL + floor(S/2)) / S) by multiplication: the numerator is
   below 2^24, and 2^40/S + 1 errs by less than 2^-16 per unit, less than
   the 1/S that separates a quotient from the next integer. */
static int ambs__div_exact(const ambs__amb_k *k, int lsum)
{
    uint64_t num = (uint64_t)(1024 * lsum + k->plan->layer_spacing / 2);
    return (int)((num * k->recip) >> 40);
}

/* (the numerator is below 2^23 and 256 N at most 2^14: exact as above) */
static int ambs__ambient_finish(const ambs__amb_k *k, int n, int lsum)
{
    int count = k->plan->count;
    int a = 255 * 256 * count - 16 * (n * k->plan->cutoff_q - ambs__div_exact(k, lsum));
    if (a < 0) a = 0;
    return (int)(((uint64_t)(a + 128 * count) * k->recip_n) >> 40);
}

/* One interior pixel at column x, unclamped: the same sums in scalar. */
static int ambs__ambient_interior_pixel(const ambs__amb_k *k, const unsigned char *depth, ptrdiff_t at, int x)
{
    int base = depth[at], n = 0, lsum = 0, i;
    unsigned range = (unsigned)(k->level_max - k->level_min);
    const int flip = k->own ? k->flips[k->own[x]] : 0;
    const int odd_column = ((x + k->odd) & 1) ^ (flip & 1);
    const int other_row = flip >> 1;
    const ptrdiff_t *off = other_row ? (odd_column ? k->offy2 : k->offy) : (odd_column ? k->off2 : k->off);
    for (i = 0; i < k->count; ++i) { /* branch-free: random depth mispredicts */
        int level = depth[at + off[i]] - base;
        int casts = (unsigned)(level - k->level_min) <= range;
        n += casts;
        lsum += level & -casts;
    }
    return ambs__ambient_finish(k, n, lsum);
}

#endif /* !AMBS__T */
#ifdef AMBS__T /* ---- the ambient kernel, once per target (AMBS__T; see the op layer) ---- */
#define ambs__v_ambient_finish AMBS__V(ambient_finish)
static AMBS__ATTR ambs__v_V16 ambs__v_ambient_finish(const ambs__amb_k *k, ambs__v_V16 n, ambs__v_V16 sl)
{
    ambs__v_V16 dh = ambs__v_shl16(ambs__v_shr16(sl, k->down), k->up);
    ambs__v_V16 dl = ambs__v_and16(ambs__v_shl16(sl, k->low_shift), ambs__v_splat16(k->low_mask));
    ambs__v_V16 e = ambs__v_sar16(
        ambs__v_sub16(ambs__v_add16(ambs__v_splat16(128), dl), ambs__v_mul16(n, ambs__v_splat16(k->cl))), 8);
    ambs__v_V16 t = ambs__v_subs_u16(ambs__v_adds_u16(dh, ambs__v_add16(ambs__v_splat16(255), e)),
                                     ambs__v_mul16(n, ambs__v_splat16(k->ch)));
    return ambs__v_sub16(t, ambs__v_subs_u16(t, ambs__v_splat16(255))); /* min 255 */
}

#define ambs__v_ambient_finish_wide AMBS__V(ambient_finish_wide)
static AMBS__ATTR ambs__v_V16 ambs__v_ambient_finish_wide(const ambs__amb_k *k, ambs__v_V16 n, ambs__v_V16 sl)
{
    const ambs__v_V16 cq = ambs__v_splat16(k->plan->cutoff_q);
    const ambs__v_V16 d_scale = ambs__v_splat16(1024 / k->plan->layer_spacing);
    const ambs__v_V32 top = ambs__v_splat32(65536 * k->plan->count + 4088 * k->plan->count);
    ambs__v_V32 lo = ambs__v_sub32(ambs__v_add32(top, ambs__v_mulw_lo(sl, d_scale)), ambs__v_mulw_lo(n, cq));
    ambs__v_V32 hi = ambs__v_sub32(ambs__v_add32(top, ambs__v_mulw_hi(sl, d_scale)), ambs__v_mulw_hi(n, cq));
    ambs__v_V16 y = ambs__v_pack32(ambs__v_shr32(lo, k->wide_shift), ambs__v_shr32(hi, k->wide_shift));
    if (k->wide_div3) y = ambs__v_mulhi16(y, ambs__v_splat16(21846));
    return ambs__v_subs_u16(y, ambs__v_splat16(4096));
}

#define ambs__v_ambient_tap AMBS__V(ambient_tap)
/* Sample i's depths for the block at p: interleaved (il 1, a constant
   once inlined), the odd columns' lanes (alt) from their own subset; with
   per-layer origins (il 2) the lanes of the other row parity (other_row)
   from that row's two. */
static AMBS__INLINE AMBS__ATTR ambs__v_V8 ambs__v_ambient_tap(const ambs__amb_k *k, const unsigned char *p,
                                                              ambs__v_V8 alt, ambs__v_V8 other_row, int i,
                                                              const int il)
{
    const ambs__v_V8 v = ambs__v_load(p + k->off[i]);
    ambs__v_V8 w;
    if (!il) return v;
    w = ambs__v_sel(alt, v, ambs__v_load(p + k->off2[i]));
    if (il == 1 || !k->flip_ranges[1]) return w; /* no origin flips a row parity */
    /* per-layer origins: the lanes of the other row parity take offy, offy2 */
    return ambs__v_sel(other_row, w, ambs__v_sel(alt, ambs__v_load(p + k->offy[i]), ambs__v_load(p + k->offy2[i])));
}

#define ambs__v_ambient_sample AMBS__V(ambient_sample)
/* One sample i of the block at p (depths b): u = L - level_min, the mask
   of the lanes it casts in (u <= range), their count n and the byte sum
   acc of u. */
static AMBS__INLINE AMBS__ATTR void ambs__v_ambient_sample(const ambs__amb_k *k, const unsigned char *p,
                                                           ambs__v_V8 alt, ambs__v_V8 other_row, int i,
                                                           const int il, ambs__v_V8 b,
                                                           ambs__v_V8 lmin, ambs__v_V8 range, ambs__v_V8 *n,
                                                           ambs__v_V8 *acc)
{
    const ambs__v_V8 u =
        ambs__v_sub8(ambs__v_subs_u8(ambs__v_ambient_tap(k, p, alt, other_row, i, il), b), lmin);
    const ambs__v_M m = ambs__v_le8(u, range);
    *n = ambs__v_dec_where(*n, m);
    *acc = ambs__v_add_where(*acc, m, u);
}

#define ambs__v_ambient_flips AMBS__V(ambient_flips)
/* The lanes of the block at column x whose layer's origin flips the
   column parity (alt becomes the other column's) and the row parity
   (other_row: 255 there), from the ranges of depths those layers hold. */
static AMBS__INLINE AMBS__ATTR void ambs__v_ambient_flips(const ambs__amb_k *k, int x, ambs__v_V8 *alt,
                                                          ambs__v_V8 *other_row)
{
    const ambs__v_V8 own = ambs__v_load(k->own + x), full = ambs__v_splat8(255);
    ambs__v_V8 f[2];
    int a, j;
    for (a = 0; a < 2; ++a) {
        f[a] = ambs__v_zero();
        for (j = 0; j < k->flip_ranges[a]; ++j) /* the ranges are disjoint: 255 at most once */
            f[a] = ambs__v_add_where(f[a], ambs__v_le8(ambs__v_sub8(own, ambs__v_splat8(k->flip_lo[a][j])),
                                                       ambs__v_splat8(k->flip_span[a][j])), full);
    }
    *alt = ambs__v_sel(f[0], *alt, ambs__v_load(k->alt[(x + k->odd + 1) & 1]));
    *other_row = f[1];
}

#define ambs__v_ambient_row_is AMBS__V(ambient_row_is)
/* Whether the row at q holds depth d in every column of the block's taps'
   reach, [dx_min, dx_max + LANES). */
static AMBS__INLINE AMBS__ATTR int ambs__v_ambient_row_is(const ambs__amb_k *k, const unsigned char *q, int d)
{
    const ambs__v_V8 v = ambs__v_splat8(d);
    ambs__v_V8 hi = ambs__v_load(q + k->dx_max), lo = hi;
    ptrdiff_t o;
    for (o = k->dx_min; o < k->dx_max; o += AMBS__LANES) {
        const ambs__v_V8 t = ambs__v_load(q + o);
        hi = ambs__v_max_u8(hi, t);
        lo = ambs__v_min_u8(lo, t);
    }
    return ambs__v_allzero(ambs__v_max_u8(ambs__v_subs_u8(hi, v), ambs__v_subs_u8(v, lo)));
}

#define ambs__v_ambient_one_depth AMBS__V(ambient_one_depth)
/* A block (at p) that cast nothing the row before: its run of rows whose
   columns within the taps' reach hold one depth, carried on by the new
   row (all of them where the run was not kept); whether it now covers the
   reach. Out of line, so that the shading loop keeps its registers (in
   line it cost random depth 7 %). */
static AMBS__NOINLINE AMBS__ATTR int ambs__v_ambient_one_depth(const ambs__amb_k *k, const unsigned char *p, int block)
{
    ambs__amb_runs *rs = k->runs;
    const int top = rs->row + k->dy_min, bottom = rs->row + k->dy_max;
    int r;
    if (rs->last[block] == bottom - 1) { /* the run goes on: the new row */
        if (rs->first[block] == bottom) rs->value[block] = p[rs->win[bottom - top] + k->dx_min];
        if (!ambs__v_ambient_row_is(k, p + rs->win[bottom - top], rs->value[block]))
            rs->first[block] = bottom + 1; /* another depth: a new run after it */
    } else { /* a new run: from the bottom row up, as far as its depth goes */
        rs->value[block] = p[rs->win[bottom - top] + k->dx_min];
        for (r = bottom; r >= top && ambs__v_ambient_row_is(k, p + rs->win[r - top], rs->value[block]); --r) {}
        rs->first[block] = r + 1;
    }
    rs->last[block] = bottom;
    return rs->first[block] <= top;
}

#define ambs__v_ambient_span_of AMBS__V(ambient_span_of)
/* Pixels [x, x1) of the row starting at depth + row, in blocks of the
   target's lanes (the last block overlaps the one before, the same bytes
   recomputed, instead of leaving a scalar tail); returns where it
   stopped. Made three times below: plain, interleaved (il 1), and
   interleaved with per-layer origins (il 2). */
static AMBS__INLINE AMBS__ATTR int ambs__v_ambient_span_of(const ambs__amb_k *k, const unsigned char *depth,
                                                           ptrdiff_t row, int x, int x1, unsigned char *dst,
                                                           const int il)
{
    const ambs__v_V8 lmin = ambs__v_splat8(k->level_min);
    const ambs__v_V8 range = ambs__v_splat8(k->level_max - k->level_min);
    const ambs__v_V8 below = ambs__v_splat8(k->level_min - 1);
    unsigned short sums[AMBS__LANES];
    unsigned char counts[AMBS__LANES];
    int i, j, flat = 1, block = 0, uncovered = 0;
    const int start = x;
    for (; x < x1; x += AMBS__LANES, ++block) {
        if (x + AMBS__LANES > x1) { /* the last block */
            if (x1 - start < AMBS__LANES) break;
            x = x1 - AMBS__LANES;
        }
        const unsigned char *p = depth + row + x;
        const ambs__v_V8 b = ambs__v_load(p);
        ambs__v_V8 alt = ambs__v_load(k->alt[(x + k->odd) & 1]), other_row = alt;
        ambs__v_V8 n = ambs__v_zero();
        if (il == 2) /* per-layer origins: the lanes whose layer flips a parity, by their own depths */
            ambs__v_ambient_flips(k, x, &alt, &other_row);
        if (k->runs && block < AMBS__AMB_RUNS && k->runs->flat[block] && ambs__v_ambient_one_depth(k, p, block)) {
            ambs__v_store(dst + x, ambs__v_splat8(255)); /* one depth over the taps' reach: nothing casts */
            flat = 1;
            continue;
        }
        ++uncovered;
        if (flat || block % 8 == 0) { /* the block's nearest sample: within threshold? */
            ambs__v_V8 hi = b;
            for (i = 0; i < k->count; ++i)
                hi = ambs__v_max_u8(hi, ambs__v_ambient_tap(k, p, alt, other_row, i, il));
            flat = ambs__v_allzero(ambs__v_subs_u8(ambs__v_subs_u8(hi, b), below));
            if (flat) {
                if (k->runs && block < AMBS__AMB_RUNS) k->runs->flat[block] = 1;
                ambs__v_store(dst + x, ambs__v_splat8(255));
                continue;
            }
        }
        if (k->runs && block < AMBS__AMB_RUNS) k->runs->flat[block] = 0; /* shaded: no run kept */
        ambs__v_V16 s_lo = ambs__v_splat16(0), s_hi = ambs__v_splat16(0), nl;
        for (i = 0; i < k->count;) {
            ambs__v_V8 acc = ambs__v_zero();
            int end = i + k->chunk < k->count ? i + k->chunk : k->count;
            for (; i < end; ++i) {
                ambs__v_ambient_sample(k, p, alt, other_row, i, il, b, lmin, range, &n, &acc);
                if (++i == end) break; /* two a turn: less loop for the same work */
                ambs__v_ambient_sample(k, p, alt, other_row, i, il, b, lmin, range, &n, &acc);
            }
            s_lo = ambs__v_add16(s_lo, ambs__v_lo16(acc));
            s_hi = ambs__v_add16(s_hi, ambs__v_hi16(acc));
        }
        nl = ambs__v_lo16(n); /* SL = SUM u + n * level_min */
        s_lo = ambs__v_add16(s_lo, ambs__v_mul16(nl, ambs__v_splat16(k->level_min)));
        nl = ambs__v_hi16(n);
        s_hi = ambs__v_add16(s_hi, ambs__v_mul16(nl, ambs__v_splat16(k->level_min)));
        if (k->pow2) { /* N | 16 taps count 16 / N times */
            ambs__v_V16 n_lo = ambs__v_shl16(ambs__v_lo16(n), k->wshift);
            ambs__v_V16 n_hi = ambs__v_shl16(ambs__v_hi16(n), k->wshift);
            ambs__v_store(dst + x, ambs__v_pack16(ambs__v_ambient_finish(k, n_lo, ambs__v_shl16(s_lo, k->wshift)),
                                                  ambs__v_ambient_finish(k, n_hi, ambs__v_shl16(s_hi, k->wshift))));
            continue;
        }
        if (k->wide) {
            ambs__v_store(dst + x, ambs__v_pack16(ambs__v_ambient_finish_wide(k, ambs__v_lo16(n), s_lo),
                                                  ambs__v_ambient_finish_wide(k, ambs__v_hi16(n), s_hi)));
            continue;
        }
        ambs__v_store(counts, n);
        ambs__v_store16(sums, s_lo);
        ambs__v_store16(sums + AMBS__LANES / 2, s_hi);
        for (j = 0; j < AMBS__LANES; ++j)
            dst[x + j] = (unsigned char)ambs__ambient_finish(k, counts[j], sums[AMBS__SUMIX(j)]);
    }
    if (k->runs) {
        k->runs->blocks = block;
        k->runs->covered = !uncovered && x >= x1;
    }
    return x;
}

#define ambs__v_ambient_span AMBS__V(ambient_span)
static AMBS__ATTR int ambs__v_ambient_span(const ambs__amb_k *k, const unsigned char *depth, ptrdiff_t row, int x,
                                           int x1, unsigned char *dst)
{
    return ambs__v_ambient_span_of(k, depth, row, x, x1, dst, 0);
}

#define ambs__v_ambient_span_il AMBS__V(ambient_span_il)
static AMBS__ATTR int ambs__v_ambient_span_il(const ambs__amb_k *k, const unsigned char *depth, ptrdiff_t row,
                                              int x, int x1, unsigned char *dst)
{
    return ambs__v_ambient_span_of(k, depth, row, x, x1, dst, 1);
}

#define ambs__v_ambient_span_flip AMBS__V(ambient_span_flip)
static AMBS__ATTR int ambs__v_ambient_span_flip(const ambs__amb_k *k, const unsigned char *depth, ptrdiff_t row,
                                                int x, int x1, unsigned char *dst)
{
    return ambs__v_ambient_span_of(k, depth, row, x, x1, dst, 2);
}

#if AMBS__TABLE8
#define ambs__v_level_of AMBS__V(level_of)
/* A layer table's levels (level_of) of the depths d, from its steps
   (ambs__level_steps): depth d's level is the sum mod 256 of the steps of
   its column (d's low 4 bits) in every group of 16 depths up to its own,
   a lookup and a masked add a group */
static AMBS__INLINE AMBS__ATTR ambs__v_V8 ambs__v_level_of(const unsigned char *steps, ambs__v_V8 d)
{
    const ambs__v_V8 i = ambs__v_low4(d);
    ambs__v_V8 level = ambs__v_lookup8(ambs__v_table8(steps), i);
    int g;
#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 8)
#pragma GCC unroll 16 /* gcc -O2 kept the groups a loop, each threshold a broadcast from a register: 1.4x slower */
#endif
    for (g = 1; g < 16; ++g)
        level = ambs__v_add_where(level, ambs__v_le8(ambs__v_splat8(16 * g), d),
                                  ambs__v_lookup8(ambs__v_table8(steps + 16 * g), i));
    return level;
}

#define ambs__v_level_map AMBS__V(level_map)
/* The n depths at p replaced by their levels; n, or 0 (none) where n is
   below a block. The last block overlaps the one before: it is loaded
   first, so that it maps the depths and not their levels. */
static AMBS__ATTR int ambs__v_level_map(const unsigned char *steps, unsigned char *p, int n)
{
    ambs__v_V8 last;
    int x;
    if (n < AMBS__LANES) return 0;
    last = ambs__v_load(p + n - AMBS__LANES);
    for (x = 0; x + AMBS__LANES < n; x += AMBS__LANES) ambs__v_store(p + x, ambs__v_level_of(steps, ambs__v_load(p + x)));
    ambs__v_store(p + n - AMBS__LANES, ambs__v_level_of(steps, last));
    return n;
}
#endif
#endif /* AMBS__T */
#ifndef AMBS__T

/* The best 8-bit ambient kernel this build and this CPU have, over [x, x1);
   returns where it stopped (x itself without one). */
static int ambs__ambient_span(const ambs__amb_k *k, const unsigned char *depth, ptrdiff_t row, int x,
                              int x1, unsigned char *dst)
{
    const ambs__kernels *v = ambs__best_kernels();
    if (!v) return x;
    return (k->own ? v->ambient_span_flip : k->plan->interleave ? v->ambient_span_il : v->ambient_span)(
        k, depth, row, x, x1, dst);
}

/* ---- the driver --------------------------------------------------------- */

/* The reach of every subset's samples: reach[0..3] = dx min, dx max,
   dy min, dy max, each including 0 (the pixel itself). */
static void ambs__plan_reach(const ambs_ambient_plan *plan, int reach[4])
{
    int i;
    reach[0] = reach[1] = reach[2] = reach[3] = 0;
    for (i = 0; i < plan->count * (plan->interleave ? 4 : 1); ++i) {
        reach[0] = plan->dx[i] < reach[0] ? plan->dx[i] : reach[0];
        reach[1] = plan->dx[i] > reach[1] ? plan->dx[i] : reach[1];
        reach[2] = plan->dy[i] < reach[2] ? plan->dy[i] : reach[2];
        reach[3] = plan->dy[i] > reach[3] ? plan->dy[i] : reach[3];
    }
}

/* Row y's samples for the kernels: sy[s][i], sample i's row clamped, and
   off[s][i], where it is relative to the pixel in elements of a row of
   `stride` (s = 0: the subset of the even columns, from plan->dx + even;
   s = 1: the odd ones'). */
static void ambs__row_samples(const ambs_ambient_plan *plan, int y, int height, ptrdiff_t stride, int even,
                              int odd, int sy[2][AMBS_MAX_SAMPLES], ptrdiff_t *off, ptrdiff_t *off2)
{
    int i;
    for (i = 0; i < plan->count; ++i) {
        sy[0][i] = ambs__clamp(y + plan->dy[even + i], 0, height - 1);
        sy[1][i] = ambs__clamp(y + plan->dy[odd + i], 0, height - 1);
        off[i] = (ptrdiff_t)(sy[0][i] - y) * stride + plan->dx[even + i];
        off2[i] = (ptrdiff_t)(sy[1][i] - y) * stride + plan->dx[odd + i];
    }
}

/* [first, last) of the positions whose every offset d in [dmin, dmax]
   stays inside 0..n-1; empty (first >= last) when there are none. */
static void ambs__interior(int n, int dmin, int dmax, int *first, int *last)
{
    *first = dmin < 0 ? -dmin : 0;
    *last = dmax > 0 ? n - dmax : n;
}

enum { AMBS__SEG = 64 }; /* a whole block of the widest target */

/* q[j] = r[clamp(first + j, 0, width - 1)] for j < n: the edge bytes
   repeated, the rest copied. */
static void ambs__gather_clamped(unsigned char *q, const unsigned char *r, int width, int first, int n)
{
    int lo = ambs__clamp(-first, 0, n), hi = ambs__clamp(width - first, 0, n);
    if (hi < lo) hi = lo;
    memset(q, r[0], (size_t)lo);
    if (hi > lo) memcpy(q + lo, r + first + lo, (size_t)(hi - lo));
    memset(q + hi, r[width - 1], (size_t)(n - hi));
}
/* The columns within reach of the left or right edge, [x0, x1) of a row:
   in segments of SEG pixels whose samples are gathered, clamped, into a
   small block (segment j of sample i at seg + 2 SEG (i + 1); interleaved, the
   odd columns' subset after them), so the vector kernel runs there too;
   ks has those offsets. even, odd: where this row's subsets start in the
   plan's offsets. */
static void ambs__ambient_edge(const ambs__amb_k *k, const ambs__amb_k *ks, const unsigned char *depth,
                               ptrdiff_t row, int width, int x0, int x1, unsigned char *dst, int even, int odd)
{
    unsigned char seg[2 * AMBS__SEG * (AMBS_MAX_SAMPLES + 1)], res[AMBS__SEG];
    const ambs_ambient_plan *plan = k->plan;
    ambs__amb_k kl = *ks;
    int x, i, j, n;
    for (x = x0; x < x1; x += AMBS__SEG) {
        n = x1 - x < AMBS__SEG ? x1 - x : AMBS__SEG;
        kl.odd = (x + k->odd) & 1; /* the segment's first column's parity */
        ambs__gather_clamped(seg, depth + row, width, x, AMBS__SEG);
        for (i = 0; i < k->count; ++i) { /* sample i's row, from column x + dx */
            ambs__gather_clamped(seg + 2 * AMBS__SEG * (i + 1), depth + row + k->off[i] - plan->dx[even + i], width,
                                 x + plan->dx[even + i], AMBS__SEG);
            if (plan->interleave)
                ambs__gather_clamped(seg + 2 * AMBS__SEG * (k->count + i + 1), depth + row + k->off2[i] - plan->dx[odd + i],
                                     width, x + plan->dx[odd + i], AMBS__SEG);
        }
        j = ambs__ambient_span(&kl, seg, 0, 0, AMBS__SEG, res);
        for (; j < n; ++j) res[j] = (unsigned char)ambs__ambient_interior_pixel(&kl, seg, j, j);
        memcpy(dst + x, res, (size_t)n);
    }
}

/* The edge columns through a ring of strips, where they fit: slot
   ambs__ring_slot(c) holds image row c's columns clamped around the left
   segment [0, SEG) and, after it, around the right one [width - SEG,
   width), pad_l more on the left and the samples' dx_max more on the
   right (strip_w in all). Each image row is then
   gathered once, not once for every sample of every row that reads it
   (at 1080p that was a third of the pass). */
enum { AMBS__RING_BYTES = 16384, AMBS__RING_ROWS = 128 };
typedef struct ambs__edge_ring {
    unsigned char strip[AMBS__RING_BYTES];
    int held[AMBS__RING_ROWS]; /* the image row in each slot, -1: none */
    int rows, mask, pad_l, strip_w; /* slots: a power of two where it fits (row
                                  c's is c & mask; a % is a division a tap),
                                  else the window's rows (mask -1); pad_l;
                                  one strip's width                    */
    ambs__amb_k k;             /* offsets within the ring              */
    const unsigned char *depth; /* the call's map and its edge columns  */
    size_t ds;
    int width, height, x_first, x_last, dy_min, dy_max;
} ambs__edge_ring;

static int ambs__edge_ring_init(ambs__edge_ring *e, const ambs__amb_k *k, const unsigned char *depth, size_t ds,
                                int width, int height, int x_first, int x_last, int dx_min, int dx_max,
                                int dy_min, int dy_max)
{
    int i;
    e->pad_l = -dx_min;
    e->strip_w = AMBS__SEG + dx_max - dx_min;
    for (e->rows = 1; e->rows < dy_max - dy_min + 1; e->rows *= 2) {}
    e->mask = e->rows - 1;
    if (e->rows > AMBS__RING_ROWS || 2 * e->rows * e->strip_w > AMBS__RING_BYTES)
        e->rows = dy_max - dy_min + 1, e->mask = -1;
    if (x_first > AMBS__SEG || width - x_last > AMBS__SEG || width < AMBS__SEG || e->rows > AMBS__RING_ROWS ||
        2 * e->rows * e->strip_w > AMBS__RING_BYTES)
        return 0;
    for (i = 0; i < e->rows; ++i) e->held[i] = -1;
    e->k = *k;
    e->depth = depth;
    e->ds = ds;
    e->width = width;
    e->height = height;
    e->x_first = x_first;
    e->x_last = x_last;
    e->dy_min = dy_min;
    e->dy_max = dy_max;
    return 1;
}

/* Row y of the edges: sy[s][i] and dx[s][i] are sample i's clamped row
   and column offset in k's even (s = 0) and odd (s = 1) columns' subset. */
static int ambs__ring_slot(const ambs__edge_ring *e, int c) { return e->mask >= 0 ? c & e->mask : c % e->rows; }

static void ambs__edge_ring_row(ambs__edge_ring *e, const ambs__amb_k *k, int y, int sy[2][AMBS_MAX_SAMPLES],
                                const int *const dx[2], unsigned char *dst)
{
    unsigned char res[AMBS__SEG];
    ptrdiff_t pair = 2 * e->strip_w, own = (ptrdiff_t)ambs__ring_slot(e, y) * pair;
    int c, i, j, side, w = e->width;
    for (c = ambs__clamp(y + e->dy_min, 0, e->height - 1); c <= ambs__clamp(y + e->dy_max, 0, e->height - 1); ++c)
        if (e->held[ambs__ring_slot(e, c)] != c) {
            unsigned char *s = e->strip + (ptrdiff_t)ambs__ring_slot(e, c) * pair;
            e->held[ambs__ring_slot(e, c)] = c;
            ambs__gather_clamped(s, e->depth + (size_t)c * e->ds, w, -e->pad_l, e->strip_w);
            ambs__gather_clamped(s + e->strip_w, e->depth + (size_t)c * e->ds, w, w - AMBS__SEG - e->pad_l, e->strip_w);
        }
    for (i = 0; i < k->count; ++i) { /* the same samples, within the ring */
        e->k.off[i] = (ptrdiff_t)ambs__ring_slot(e, sy[0][i]) * pair - own + dx[0][i];
        e->k.off2[i] = (ptrdiff_t)ambs__ring_slot(e, sy[1][i]) * pair - own + dx[1][i];
    }
    for (side = 0; side < 2; ++side) { /* the left segment, then the right */
        int x0 = side ? w - AMBS__SEG : 0;
        ptrdiff_t at = own + e->pad_l + (side ? e->strip_w : 0);
        e->k.odd = (x0 + k->odd) & 1;
        j = ambs__ambient_span(&e->k, e->strip, at, 0, AMBS__SEG, res);
        for (; j < AMBS__SEG; ++j) res[j] = (unsigned char)ambs__ambient_interior_pixel(&e->k, e->strip, at + j, j);
        if (side) memcpy(dst + e->x_last, res + (e->x_last - x0), (size_t)(w - e->x_last));
        else memcpy(dst, res, (size_t)e->x_first);
    }
}

/* A plan with a layer table: the map's levels go through level_of before
   the kernels compare them. Tiles of the output are done at a time: every
   level a tile's taps read, clamped at the image's edges as the reference
   clamps them and mapped, is gathered into a small block first, so the
   vector kernel runs on it unclamped (the same integers as the reference
   pixel, which maps each tap). A tile whose depths are all one casts
   nothing and is set whole, unmapped. A reach too wide for the block
   falls back to the reference pixel itself. */
enum { AMBS__TILE_BYTES = 16384, AMBS__TILE_ROWS = 32 };

/* level_of for the vector kernels (ambs__v_level_of): each group of 16
   depths' levels less the group's below, mod 256, so that a depth's level
   is the sum of its column's steps up to its group */
static void ambs__level_steps(const unsigned char level_of[256], unsigned char steps[256])
{
    int d;
    for (d = 0; d < 256; ++d) steps[d] = (unsigned char)(level_of[d] - (d >= 16 ? level_of[d - 16] : 0));
}

/* The tiles for a plan's reach (ambs__plan_reach): *rows rows (from
   AMBS__TILE_ROWS, halved until the taps of a tile one pixel wide fill at
   most half of AMBS__TILE_BYTES), and returned the width in pixels the
   bytes leave at that height (below 1: no tile holds one pixel's taps) */
static int ambs__layer_tile(const int reach[4], int *rows)
{
    const int pad_x = reach[1] - reach[0], pad_y = reach[3] - reach[2];
    *rows = AMBS__TILE_ROWS;
    /* in 64 bits: a plan's reach may be 2 AMBS_MAX_SHIFT + 1 each way, whose block overflows an int */
    while (*rows > 1 && (long long)(*rows + pad_y) * (1 + pad_x) * 2 > AMBS__TILE_BYTES) *rows /= 2;
    return AMBS__TILE_BYTES / (*rows + pad_y) - pad_x;
}

static void ambs__ambient_rows_layered(const ambs_ambient_plan *plan, const unsigned char *depth, int width,
                                       int height, size_t ds, int y0, int y1, unsigned char *first_out, size_t os)
{
    const ambs__kernels *v = ambs__best_kernels();
    unsigned char tile[AMBS__TILE_BYTES], steps[256];
    unsigned char flips[256]; /* by depth: bit 0 its layer's origin flips the column parity, bit 1 the row's */
    ambs__amb_k k, kt;
    int reach[4], pad_l, pad_r, pad_t, pad_b, rows, tw, ty, tx, x, y, r, i, any_flip = 0;
    ambs__amb_k_init(&k, plan);
    for (i = 1; plan->interleave && i < plan->layer_count; ++i) /* an origin of the other parity than layer 0's */
        any_flip |= ((plan->layer_pattern_x[i] ^ plan->layer_pattern_x[0]) |
                     (plan->layer_pattern_y[i] ^ plan->layer_pattern_y[0])) & 1;
    for (i = 0; any_flip && i < 256; ++i) { /* relative to layer 0's origin, which the rows' offsets take */
        const int layer = ambs__layer_of(plan, 2.0f * (float)i);
        flips[i] = (unsigned char)(((plan->layer_pattern_x[layer] ^ plan->layer_pattern_x[0]) & 1) |
                                   ((plan->layer_pattern_y[layer] ^ plan->layer_pattern_y[0]) & 1) << 1);
    }
    for (i = 0; any_flip && i < 256; ++i) /* the same as ranges of depths, one axis after the other */
        for (r = 0; r < 2; ++r)
            if ((flips[i] >> r & 1) && (i == 0 || !(flips[i - 1] >> r & 1))) {
                int end = i;
                while (end < 255 && (flips[end + 1] >> r & 1)) ++end;
                k.flip_lo[r][k.flip_ranges[r]] = (unsigned char)i;
                k.flip_span[r][k.flip_ranges[r]++] = (unsigned char)(end - i);
            }
    if (any_flip) k.flips = flips;
    ambs__level_steps(plan->level_of, steps);
    ambs__plan_reach(plan, reach);
    pad_l = -reach[0], pad_r = reach[1], pad_t = -reach[2], pad_b = reach[3];
    tw = ambs__layer_tile(reach, &rows);
    if (tw < 1) { /* no tile holds one pixel's taps */
        for (y = y0; y < y1; ++y)
            for (x = 0; x < width; ++x)
                first_out[(size_t)(y - y0) * os + (size_t)x] =
                    (unsigned char)ambs__ambient_u8_pixel(plan, depth, ds, width, height, x, y);
        return;
    }
    for (ty = y0; ty < y1; ty += rows) {
        int th = y1 - ty < rows ? y1 - ty : rows;
        for (tx = 0; tx < width; tx += tw) {
            int n = width - tx < tw ? width - tx : tw, bs = n + pad_l + pad_r, flat = 1, all = (th + pad_t + pad_b) * bs;
            for (r = 0; r < th + pad_t + pad_b; ++r) { /* tile row r: image row ty - pad_t + r, clamped */
                unsigned char *t = tile + (size_t)r * (size_t)bs;
                int c = ambs__clamp(ty - pad_t + r, 0, height - 1);
                ambs__gather_clamped(t, depth + (size_t)c * ds, width, tx - pad_l, bs);
                flat = flat && !memcmp(t, r ? tile : t + 1, (size_t)(r ? bs : bs - 1)); /* row 0 one depth, each row row 0 */
            }
            if (flat) { /* every tap one depth: nothing casts (level_min >= 1, as where the sweep's runs go on) */
                for (y = ty; y < ty + th; ++y) memset(first_out + (size_t)(y - y0) * os + (size_t)tx, 255, (size_t)n);
                continue;
            }
            for (x = v && v->level_map ? v->level_map(steps, tile, all) : 0; x < all; ++x) tile[x] = plan->level_of[tile[x]];
            kt = k;
            kt.odd = (tx + k.odd) & 1; /* the tile's first column's parity */
            for (y = ty; y < ty + th; ++y) {
                ptrdiff_t row = (ptrdiff_t)(y - ty + pad_t) * bs + pad_l;
                unsigned char *dst = first_out + (size_t)(y - y0) * os + (size_t)tx;
                int even = ambs__subset(plan, -k.odd, y, 0), odd = ambs__subset(plan, 1 - k.odd, y, 0);
                int even_y = ambs__subset(plan, -k.odd, y + 1, 0), odd_y = ambs__subset(plan, 1 - k.odd, y + 1, 0);
                for (i = 0; i < plan->count; ++i) { /* within the tile no tap needs a clamp */
                    kt.off[i] = (ptrdiff_t)plan->dy[even + i] * bs + plan->dx[even + i];
                    kt.off2[i] = (ptrdiff_t)plan->dy[odd + i] * bs + plan->dx[odd + i];
                    kt.offy[i] = (ptrdiff_t)plan->dy[even_y + i] * bs + plan->dx[even_y + i];
                    kt.offy2[i] = (ptrdiff_t)plan->dy[odd_y + i] * bs + plan->dx[odd_y + i];
                }
                if (any_flip) kt.own = depth + (size_t)y * ds + (size_t)tx; /* each pixel's layer, by its own depth */
                x = ambs__ambient_span(&kt, tile, row, 0, n, dst);
                for (; x < n; ++x) dst[x] = (unsigned char)ambs__ambient_interior_pixel(&kt, tile, row + x, x);
            }
        }
    }
}

/* The driver's state over a map's rows, kept between calls on the same
   map (the fused call's bands): the kernel's offsets, the edge ring's rows
   and the runs go on from the last row done instead of starting again. */
typedef struct ambs__amb_sweep {
    const ambs_ambient_plan *plan;
    const unsigned char *depth;
    int width, height, x_first, x_last, reach[4], use_ring;
    int done; /* the last row shaded, else -2 (none: -1 would be the row before row 0) */
    size_t ds;
    ambs__amb_k k, ks; /* the interior's (with the runs), the edges' without the ring */
    ambs__edge_ring ring;
    ambs__amb_runs runs;
} ambs__amb_sweep;

static void ambs__amb_sweep_init(ambs__amb_sweep *sw, const ambs_ambient_plan *plan, const unsigned char *depth,
                                 int width, int height, size_t ds)
{
    int i, *reach = sw->reach;
    sw->plan = plan;
    sw->depth = depth;
    sw->width = width;
    sw->height = height;
    sw->ds = ds;
    sw->done = -2;
    if (plan->layer_count) return; /* its tiles keep nothing */
    ambs__amb_k_init(&sw->k, plan);
    sw->ks = sw->k;
    for (i = 0; i < plan->count; ++i) {
        sw->ks.off[i] = 2 * AMBS__SEG * (i + 1);
        sw->ks.off2[i] = plan->interleave ? 2 * AMBS__SEG * (plan->count + i + 1) : sw->ks.off[i];
    }
    ambs__plan_reach(plan, reach);
    ambs__interior(width, reach[0], reach[1], &sw->x_first, &sw->x_last);
    if (sw->x_last < sw->x_first) sw->x_last = sw->x_first = width; /* no interior column */
    sw->use_ring = ambs__edge_ring_init(&sw->ring, &sw->k, depth, ds, width, height, sw->x_first, sw->x_last,
                                        reach[0], reach[1], reach[2], reach[3]);
    /* The runs: set after ks and the ring took their copies of k, which
       keep none (their columns are not the interior's). One depth over
       the reach casts nothing because level_min >= 1: a tap of the pixel's
       own depth never casts (section 8; a plan that says otherwise is
       refused by ambs__check_plan). */
    AMBSHADOW_ASSERT(plan->level_min >= 1);
    if (reach[3] - reach[2] < AMBS__AMB_RUN_ROWS) {
        const int blocks = width / 16 + 2 < AMBS__AMB_RUNS ? width / 16 + 2 : AMBS__AMB_RUNS; /* the narrowest lanes' */
        sw->k.runs = &sw->runs;
        sw->k.dx_min = reach[0], sw->k.dx_max = reach[1], sw->k.dy_min = reach[2], sw->k.dy_max = reach[3];
        for (i = 0; i < blocks; ++i) { /* no run yet */
            sw->runs.last[i] = -2 - AMBSHADOW_MAX_DIMENSION;
            sw->runs.flat[i] = 1; /* a run tried at once: where it fails, one row read */
        }
        sw->runs.covered = 0;
    }
}

/* Rows y0..y1-1 of the sweep's map into first_out (row y0), rows os apart. */
static void ambs__amb_sweep_rows(ambs__amb_sweep *sw, int y0, int y1, unsigned char *first_out, size_t os)
{
    const ambs_ambient_plan *plan = sw->plan;
    const unsigned char *depth = sw->depth;
    const int *reach = sw->reach;
    const size_t ds = sw->ds;
    ambs__amb_k *k = &sw->k;
    ambs__amb_runs *runs = &sw->runs;
    const int width = sw->width, height = sw->height;
    int x, y, i, x_first, x_last;
    if (plan->layer_count) {
        ambs__ambient_rows_layered(plan, depth, width, height, ds, y0, y1, first_out, os);
        return;
    }
    x_first = sw->x_first;
    x_last = sw->x_last;
    if (sw->done != y0 - 1) runs->covered = 0; /* not the row after the last call's: no run carried on */
    sw->done = y1 - 1;
    for (y = y0; y < y1; ++y) {
        ptrdiff_t row = (ptrdiff_t)((size_t)y * ds);
        unsigned char *dst = first_out + (size_t)(y - y0) * os;
        int even = ambs__subset(plan, -k->odd, y, 0), odd = ambs__subset(plan, 1 - k->odd, y, 0);
        int sy[2][AMBS_MAX_SAMPLES];
        const int *const dx[2] = {plan->dx + even, plan->dx + odd};
        ambs__row_samples(plan, y, height, (ptrdiff_t)ds, even, odd, sy, k->off, k->off2);
        if (k->runs) {
            runs->row = y;
            for (i = reach[2]; i <= reach[3]; ++i)
                runs->win[i - reach[2]] = (ptrdiff_t)(ambs__clamp(y + i, 0, height - 1) - y) * (ptrdiff_t)ds;
        }
        if (sw->use_ring) {
            ambs__edge_ring_row(&sw->ring, k, y, sy, dx, dst);
        } else { /* a reach too wide for the ring: each row gathers its own */
            ambs__ambient_edge(k, &sw->ks, depth, row, width, 0, x_first, dst, even, odd);
            ambs__ambient_edge(k, &sw->ks, depth, row, width, x_last, width, dst, even, odd);
        }
        if (k->runs && runs->covered &&
            !memcmp(depth + (size_t)ambs__clamp(y + reach[3], 0, height - 1) * ds,
                    depth + (size_t)ambs__clamp(y - 1 + reach[3], 0, height - 1) * ds, (size_t)width)) {
            /* every block's run covered the row before and the new row
               repeats the last: they all go on, the interior casts nothing */
            for (i = 0; i < runs->blocks; ++i) runs->last[i] = y + reach[3];
            memset(dst + x_first, 255, (size_t)(x_last - x_first));
            continue;
        }
        x = ambs__ambient_span(k, depth, row, x_first, x_last, dst);
        for (; x < x_last; ++x) dst[x] = (unsigned char)ambs__ambient_interior_pixel(k, depth, row + x, x);
    }
}

/* A sweep of the call's own, on the stack (30 KB), kept out of line so
   that a layer table's tiles (which keep nothing) do not stack their own
   frame on it. */
static AMBS__NOINLINE void ambs__ambient_rows_swept(const ambs_ambient_plan *plan, const unsigned char *depth,
                                                    int width, int height, size_t ds, int y0, int y1,
                                                    unsigned char *first_out, size_t os)
{
    ambs__amb_sweep sw;
    ambs__amb_sweep_init(&sw, plan, depth, width, height, ds);
    ambs__amb_sweep_rows(&sw, y0, y1, first_out, os);
}

/* Rows y0..y1-1 of a checked call; row y goes to first_out + (y - y0) os. */
static void ambs__ambient_rows(const ambs_ambient_plan *plan, const unsigned char *depth, int width,
                               int height, size_t ds, int y0, int y1, unsigned char *first_out, size_t os)
{
    if (plan->layer_count) ambs__ambient_rows_layered(plan, depth, width, height, ds, y0, y1, first_out, os);
    else ambs__ambient_rows_swept(plan, depth, width, height, ds, y0, y1, first_out, os);
}

static ambs_result ambs__ambient_u8_rows(const ambs_ambient_plan *plan,
    const unsigned char *depth, int width, int height, int depth_stride,
    unsigned char *out, int out_stride, int y0, int y1)
{
    ambs_ambient_plan own;
    size_t ds, os;
    ambs_result r;
    if (!plan) return AMBS_ERR_NULL_POINTER;
    own = *plan; /* the call's own copy: an output may hold the caller's struct */
    plan = &own;
    r = ambs__check_ambient_u8(plan, depth, width, height, depth_stride, out, out_stride, y0, y1, &ds, &os);
    if (r != AMBS_OK) return r;
    ambs__ambient_rows(plan, depth, width, height, ds, y0, y1, out + (size_t)y0 * os, os);
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_ambient_u8_rows(
    const ambs_ambient_plan *plan, ambs_image depth, ambs_image out, int y0, int y1)
{
    if (!ambs__image_fits(out, depth, 0))
        return AMBS_ERR_BAD_SIZE;
    return ambs__ambient_u8_rows(plan, (const unsigned char *)depth.pixels, depth.width, depth.height,
        depth.stride, (unsigned char *)out.pixels, out.stride, y0, y1);
}

AMBSHADOW_DEF ambs_result ambs_ambient_u8(const ambs_ambient_plan *plan, ambs_image depth, ambs_image out)
{
    return ambs_ambient_u8_rows(plan, depth, out, 0, depth.height);
}

AMBSHADOW_DEF ambs_result ambs_ambient_u8_reference(const ambs_ambient_plan *plan, ambs_image depth, ambs_image out)
{
    return ambs_ambient_u8_reference_rows(plan, depth, out, 0, depth.height);
}

/* ==========================================================================
   [4] AMBIENT, FLOAT: the seed's float expressions
   Inside: the reference (ambs__ambient_f32_pixel,
   ambs_ambient_f32_reference_rows), the kernel (ambs__v_ambient_f32_span,
   once per target), the driver (ambs_ambient_f32_rows, ambs_ambient_f32).
   GLSL: AMBS_GL_FS_AMBIENT_F32; GL driver: ambs__gl_ambient_pass (block [10]).
   Tests: tests/cpu/ambient.c, hard.c; GL: tests/test_gl.c (test_float_path).
   ========================================================================== */

/* ---- the reference ---------------------------------------------------------- */

static const float *ambs__f32_at(const float *base, size_t stride, int x, int y)
{
    return (const float *)(const void *)((const unsigned char *)base + (size_t)y * stride) + x;
}

/* A float depth through a plan's layer table: layer i's depth L_i / 255
   goes to 4 i / 255, linearly between two layers, clamped below the first
   and above the last; NaN stays NaN. (With a table depth_scale is 1.) */
static float ambs__layer_depth(const ambs_ambient_plan *plan, float d)
{
    const unsigned char *layer = plan->layers;
    float level = d * 255.0f;
    int i, n = plan->layer_count;
    if (!n) return d;
    if (!(level > (float)layer[0])) return level != level ? level : 0.0f;
    if (level >= (float)layer[n - 1]) return (float)(4 * (n - 1)) / 255.0f;
    for (i = 0; level >= (float)layer[i + 1]; ++i) {}
    return (4.0f * (float)i + 4.0f * (level - (float)layer[i]) / (float)(layer[i + 1] - layer[i])) / 255.0f;
}

static float ambs__ambient_f32_pixel(const ambs_ambient_plan *plan, const float *depth,
                                     size_t stride, int width, int height, int x, int y)
{
    const int layered = plan->layer_count != 0; /* most plans: no call a tap */
    float base = *ambs__f32_at(depth, stride, x, y);
    float ambient = 1.0f;
    int i, first = ambs__subset(plan, x, y, layered ? ambs__layer_of(plan, 2.0f * (base * 255.0f)) : 0);
    if (layered) base = ambs__layer_depth(plan, base);
    for (i = first; i < first + plan->count; ++i) {
        int sx = ambs__clamp(x + plan->dx[i], 0, width - 1);
        int sy = ambs__clamp(y + plan->dy[i], 0, height - 1);
        float tap = *ambs__f32_at(depth, stride, sx, sy);
        float diff = ((layered ? ambs__layer_depth(plan, tap) : tap) - base) * plan->depth_scale;
        if (diff < plan->cutoff && diff > plan->threshold) ambient -= (plan->cutoff - diff) * plan->tap_weight;
    }
    return ambient < 0.0f ? 0.0f : (ambient > 1.0f ? 1.0f : ambient);
}

static ambs_result ambs__check_ambient_f32(const ambs_ambient_plan *plan, const float *depth, int width,
                                           int height, int depth_stride, float *out, int out_stride, int y0,
                                           int y1, size_t *ds, size_t *os)
{
    ambs_result r;
    int fs = (int)sizeof(float);
    if ((r = ambs__check_plan(plan)) != AMBS_OK) return r;
    if ((r = ambs__check_image(depth, width, height, depth_stride, fs, fs, ds)) != AMBS_OK) return r;
    if ((r = ambs__check_image(out, width, height, out_stride, fs, fs, os)) != AMBS_OK) return r;
    if ((r = ambs__check_rows(height, y0, y1)) != AMBS_OK) return r;
    if (ambs__overlap(depth, *ds, fs, out, *os, fs, width, height)) return AMBS_ERR_OVERLAP;
    return AMBS_OK;
}

static ambs_result ambs__ambient_f32_reference_rows(const ambs_ambient_plan *plan,
    const float *depth, int width, int height, int depth_stride,
    float *out, int out_stride, int y0, int y1)
{
    ambs_ambient_plan own;
    size_t ds, os;
    int x, y;
    ambs_result r;
    if (!plan) return AMBS_ERR_NULL_POINTER;
    own = *plan; /* the call's own copy: an output may hold the caller's struct */
    plan = &own;
    r = ambs__check_ambient_f32(plan, depth, width, height, depth_stride, out, out_stride, y0, y1, &ds, &os);
    if (r != AMBS_OK) return r;
    for (y = y0; y < y1; ++y) {
        float *row = (float *)(void *)((unsigned char *)out + (size_t)y * os);
        for (x = 0; x < width; ++x)
            row[x] = ambs__ambient_f32_pixel(plan, depth, ds, width, height, x, y);
    }
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_ambient_f32_reference_rows(
    const ambs_ambient_plan *plan, ambs_image depth, ambs_image out, int y0, int y1)
{
    if (!ambs__image_fits(out, depth, 0))
        return AMBS_ERR_BAD_SIZE;
    return ambs__ambient_f32_reference_rows(plan, (const float *)depth.pixels, depth.width, depth.height,
        depth.stride, (float *)out.pixels, out.stride, y0, y1);
}

/* ---- the fast float ambient path -----------------------------------------
   Section 3's float expressions, lane by lane in sample order: the same
   operations on the same floats as ambs__ambient_f32_pixel, so the same
   results wherever the compiler keeps each operation separate (ISO C
   modes; a build that fuses a * b - c into one instruction may round
   differently in either path). Offsets are in floats; interleaved, the
   lanes of the odd columns take off2 (alt: 32-bit lane masks). */
typedef struct ambs__f32_k {
    const ambs_ambient_plan *plan;
    int count, odd;                   /* odd: (x + pattern_x) & 1 at x = 0 */
    ptrdiff_t off[AMBS_MAX_SAMPLES], off2[AMBS_MAX_SAMPLES];
    uint32_t alt[2][16];
} ambs__f32_k;

#endif /* !AMBS__T */
#if defined(AMBS__T) && AMBS__F32 /* ---- the float ambient kernel, once per target ---- */
#define ambs__v_ambient_f32_span AMBS__V(ambient_f32_span)
static AMBS__ATTR int ambs__v_ambient_f32_span(const ambs__f32_k *k, const float *row, int x, int x1, float *dst)
{
    const int lanes = AMBS__LANES / 4;
    const ambs__v_VF scale = ambs__v_splatf(k->plan->depth_scale);
    const ambs__v_VF lo = ambs__v_splatf(k->plan->threshold);
    const ambs__v_VF hi = ambs__v_splatf(k->plan->cutoff);
    const ambs__v_VF w = ambs__v_splatf(k->plan->tap_weight);
    const int il = k->plan->interleave;
    const int start = x;
    int i;
    for (; x < x1; x += lanes) {
        if (x + lanes > x1) { /* the last block overlaps the one before */
            if (x1 - start < lanes) break;
            x = x1 - lanes;
        }
        const float *p = row + x;
        const ambs__v_VF b = ambs__v_loadf(p);
        const ambs__v_MF alt = ambs__v_maskf(k->alt[(x + k->odd) & 1]);
        ambs__v_VF a = ambs__v_splatf(1.0f);
        for (i = 0; i < k->count; ++i) {
            ambs__v_VF v = ambs__v_loadf(p + k->off[i]), diff;
            if (il) v = ambs__v_self(alt, v, ambs__v_loadf(p + k->off2[i]));
            diff = ambs__v_mulf(ambs__v_subf(v, b), scale);
            a = ambs__v_subf_where(a, ambs__v_betweenf(diff, lo, hi), ambs__v_mulf(ambs__v_subf(hi, diff), w));
        }
        ambs__v_storef(dst + x, ambs__v_minf(ambs__v_maxf(a, ambs__v_splatf(0.0f)), ambs__v_splatf(1.0f)));
    }
    return x;
}
#endif /* AMBS__T */
#ifndef AMBS__T

/* The best float ambient kernel this build and this CPU have, over [x, x1);
   returns where it stopped (x itself without one). */
static int ambs__ambient_f32_span(const ambs__f32_k *k, const float *row, int x, int x1, float *dst)
{
    const ambs__kernels *v = ambs__best_kernels();
    return v && v->ambient_f32_span ? v->ambient_f32_span(k, row, x, x1, dst) : x;
}

/* The fast path: each row's samples clamped once, the interior columns
   through the vector kernel, the columns within reach of an edge (and the
   rest of a row too short for a block) by the reference pixel. */
static ambs_result ambs__ambient_f32_rows(const ambs_ambient_plan *plan,
    const float *depth, int width, int height, int depth_stride,
    float *out, int out_stride, int y0, int y1)
{
    ambs_ambient_plan own;
    size_t ds, os, fstride;
    ambs__f32_k k;
    int x, y, i, x_first, x_last, reach[4];
    ambs_result r;
    if (!plan) return AMBS_ERR_NULL_POINTER;
    own = *plan; /* the call's own copy: an output may hold the caller's struct */
    plan = &own;
    r = ambs__check_ambient_f32(plan, depth, width, height, depth_stride, out, out_stride, y0, y1, &ds, &os);
    if (r != AMBS_OK) return r;
    fstride = ds / sizeof(float);
    k.plan = plan;
    k.count = plan->count;
    k.odd = (int)((unsigned)plan->pattern_x & 1u);
    for (i = 0; i < 16; ++i) {
        k.alt[0][i] = i & 1 ? 0xffffffffu : 0u;
        k.alt[1][i] = i & 1 ? 0u : 0xffffffffu;
    }
    ambs__plan_reach(plan, reach);
    ambs__interior(width, reach[0], reach[1], &x_first, &x_last);
    if (x_last < x_first) x_last = x_first = width; /* no interior column */
    /* a layer table maps every tap through its piecewise-linear table: the
       float kernel reads raw depths, so those plans take the pixel */
    if (plan->layer_count) x_first = x_last = width;
    for (y = y0; y < y1; ++y) {
        const float *row = depth + (size_t)y * fstride;
        float *dst = (float *)(void *)((unsigned char *)out + (size_t)y * os);
        int even = ambs__subset(plan, -k.odd, y, 0), odd = ambs__subset(plan, 1 - k.odd, y, 0);
        int sy[2][AMBS_MAX_SAMPLES];
        ambs__row_samples(plan, y, height, (ptrdiff_t)fstride, even, odd, sy, k.off, k.off2);
        for (x = 0; x < x_first; ++x) dst[x] = ambs__ambient_f32_pixel(plan, depth, ds, width, height, x, y);
        for (x = ambs__ambient_f32_span(&k, row, x_first, x_last, dst); x < width; ++x)
            dst[x] = ambs__ambient_f32_pixel(plan, depth, ds, width, height, x, y);
    }
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_ambient_f32_rows(
    const ambs_ambient_plan *plan, ambs_image depth, ambs_image out, int y0, int y1)
{
    if (!ambs__image_fits(out, depth, 0))
        return AMBS_ERR_BAD_SIZE;
    return ambs__ambient_f32_rows(plan, (const float *)depth.pixels, depth.width, depth.height, depth.stride,
        (float *)out.pixels, out.stride, y0, y1);
}

AMBSHADOW_DEF ambs_result ambs_ambient_f32(const ambs_ambient_plan *plan, ambs_image depth, ambs_image out)
{
    return ambs_ambient_f32_rows(plan, depth, out, 0, depth.height);
}

AMBSHADOW_DEF ambs_result ambs_ambient_f32_reference(const ambs_ambient_plan *plan, ambs_image depth, ambs_image out)
{
    return ambs_ambient_f32_reference_rows(plan, depth, out, 0, depth.height);
}

/* ==========================================================================
   [5] BLUR: the separable Gaussian, plain or depth-aware
   Inside: the parameters and the plan (ambs_blur_plan_init), the checks,
   the reference (ambs__blur_tap_line, ambs_blur_u8_reference), the kernel
   (ambs__v_blur_span, once per target), the driver (ambs__blur_pass:
   ambs_blur_u8, ambs_blur_u8_h_rows, ambs_blur_u8_v_rows), the float blur
   (ambs_blur_f32).
   GLSL: AMBS_GL_FS_BLUR; GL driver: ambs__gl_blur_passes (block [10]).
   Tests: tests/cpu/blur.c, hard.c; GL == CPU: tests/test_gl.c.
   ========================================================================== */

AMBSHADOW_DEF ambs_blur_params ambs_blur_default(void)
{
    ambs_blur_params p;
    p.sigma = 2.0f;
    p.shape = AMBS_BLUR_GAUSSIAN;
    p.depth_aware = 0;
    p.depth_tolerance = 0.01f;
    p.layers = NULL;
    p.layer_count = 0;
    return p;
}

AMBSHADOW_DEF ambs_result ambs_blur_plan_init(ambs_blur_plan *plan,
                                              const ambs_blur_params *params)
{
    double w[2 * AMBS_MAX_BLUR_RADIUS + 1], total = 0.0;
    int k, sum = 0, radius;
    if (!plan || !params) return AMBS_ERR_NULL_POINTER;
    if (!ambs__finite(params->sigma) || !ambs__finite(params->depth_tolerance))
        return AMBS_ERR_NOT_FINITE;
    if (params->sigma < 0.0f || params->sigma > (float)(AMBS_MAX_BLUR_RADIUS / 3.0)) /* that float itself too */
        return AMBS_ERR_BAD_SIGMA;
    if (params->depth_tolerance < 0.0f || params->depth_tolerance > 1.0f)
        return AMBS_ERR_BAD_TOLERANCE;
    if (params->shape != AMBS_BLUR_GAUSSIAN && params->shape != AMBS_BLUR_BOX) return AMBS_ERR_BAD_ARGUMENT;
    if ((params->layers != NULL) != (params->layer_count != 0) ||
        (params->layers && !ambs__layers_ok(params->layers, params->layer_count)))
        return AMBS_ERR_BAD_LAYERS;
    radius = (int)ceil((double)params->sigma * 3.0);
    if (radius > AMBS_MAX_BLUR_RADIUS) radius = AMBS_MAX_BLUR_RADIUS; /* the float nearest 64 / 3 is above it */
    if (params->shape == AMBS_BLUR_BOX) /* variance r (r + 1) / 3 = sigma^2 */
        radius = (int)floor((sqrt(1.0 + 12.0 * (double)params->sigma * (double)params->sigma) - 1.0) / 2.0 + 0.5);
    memset(plan, 0, sizeof *plan);
    plan->radius = radius;
    plan->depth_aware = params->depth_aware != 0;
    plan->tolerance_levels = (int)floor((double)params->depth_tolerance * 255.0);
    for (k = 1; k < params->layer_count; ++k) /* below every gap of the table */
        if (plan->tolerance_levels > params->layers[k] - params->layers[k - 1] - 1)
            plan->tolerance_levels = params->layers[k] - params->layers[k - 1] - 1;
    if (radius == 0) {
        plan->weight[0] = 65536;
        return AMBS_OK;
    }
    for (k = -radius; k <= radius; ++k) {
        double s = (double)params->sigma;
        w[k + radius] = params->shape == AMBS_BLUR_BOX ? 1.0 : exp(-(double)(k * k) / (2.0 * s * s));
        total += w[k + radius];
    }
    for (k = 0; k <= 2 * radius; ++k) {
        plan->weight[k] = (int)floor(w[k] / total * 65536.0 + 0.5);
        sum += plan->weight[k];
    }
    plan->weight[radius] += 65536 - sum; /* weights sum to exactly 1.0 */
    return AMBS_OK;
}

/* One output pixel of a blur pass along a line of n pixels: v[i * vstep]
   are the values, d[i * dstep] the depths (d NULL: the plain blur). */
static int ambs__blur_tap_line(const ambs_blur_plan *plan, const unsigned char *v,
                               ptrdiff_t vstep, const unsigned char *d, ptrdiff_t dstep, int n,
                               int i)
{
    int r = plan->radius, k, sum = 0, wsum = 0;
    int centre = d ? d[(ptrdiff_t)i * dstep] : 0;
    for (k = -r; k <= r; ++k) {
        ptrdiff_t j = (ptrdiff_t)ambs__clamp(i + k, 0, n - 1);
        int q = plan->weight[k + r];
        if (d) {
            int dd = d[j * dstep] - centre;
            if (dd > plan->tolerance_levels || -dd > plan->tolerance_levels) continue;
            wsum += q;
        }
        sum += q * v[j * vstep];
    }
    if (!d) return (sum + 32768) >> 16;
    return (2 * sum + wsum) / (2 * wsum);
}

/* A blur plan is the caller's struct too (section 7): a radius the weight
   array holds, weights in 0..65536 summing to 65536 (so sums stay below
   2^25), depth_aware 0 or 1, tolerance_levels 0..255, and for a
   depth-aware plan a centre weight above 0: the centre is the one tap
   always kept, so the kept weights never sum to 0. */
static ambs_result ambs__check_blur_plan(const ambs_blur_plan *plan)
{
    int k, sum = 0;
    if (!plan) return AMBS_ERR_NULL_POINTER;
    if (plan->radius < 0 || plan->radius > AMBS_MAX_BLUR_RADIUS) return AMBS_ERR_BAD_PLAN;
    for (k = 0; k <= 2 * plan->radius; ++k) {
        if (plan->weight[k] < 0 || plan->weight[k] > 65536) return AMBS_ERR_BAD_PLAN;
        sum += plan->weight[k];
    }
    if (sum != 65536 || (plan->depth_aware != 0 && plan->depth_aware != 1) ||
        (plan->depth_aware && plan->weight[plan->radius] == 0) || plan->tolerance_levels < 0 ||
        plan->tolerance_levels > 255)
        return AMBS_ERR_BAD_PLAN;
    return AMBS_OK;
}

static ambs_result ambs__check_blur(const ambs_blur_plan *plan,
    const unsigned char *src, int width, int height, int src_stride,
    const unsigned char *depth, int depth_stride,
    unsigned char *dst, int dst_stride, int y0, int y1,
    size_t *ss, size_t *ds, size_t *os)
{
    ambs_result r;
    if ((r = ambs__check_blur_plan(plan)) != AMBS_OK) return r;
    if ((r = ambs__check_image(src, width, height, src_stride, 1, 1, ss)) != AMBS_OK) return r;
    if (plan->depth_aware &&
        (r = ambs__check_image(depth, width, height, depth_stride, 1, 1, ds)) != AMBS_OK)
        return r;
    if ((r = ambs__check_image(dst, width, height, dst_stride, 1, 1, os)) != AMBS_OK) return r;
    if ((r = ambs__check_rows(height, y0, y1)) != AMBS_OK) return r;
    if (ambs__overlap(src, *ss, 1, dst, *os, 1, width, height)) return AMBS_ERR_OVERLAP;
    if (plan->depth_aware && ambs__overlap(depth, *ds, 1, dst, *os, 1, width, height))
        return AMBS_ERR_OVERLAP;
    return AMBS_OK;
}

/* The plain blur in 16-bit lanes with 32-bit sums: tap k of pixel j is
   first[k * step + j]; a symmetric kernel (what ambs_blur_plan_init makes)
   adds the two taps of equal weight first (<= 510) and multiplies once.
   Every weight is below 65536 (the identity plan is not sent here).
   Flat blocks: where every tap is 255 (no shade anywhere near), the sum is
   255 * 65536 and the result exactly 255. Along a row the taps lie side by
   side and a few loads hold them all (every block tried, 64 blocks at a
   time ahead of them: a few operations against the kernel's hundred); the
   vertical pass keeps the last shaded row of each block (ambs__blur_swept),
   one new row a block. A row whose taps are all 255 the driver sets
   whole, after one vector test of each source row (ambs__unshaded): 45 %
   of the scene's rows. */
/* The taps a kernel sums, as terms: a symmetric kernel's pairs of equal
   weight added first (t < R: taps t and 2R - t; t = R: the centre), else
   each tap; the weights of two terms side by side as one 32-bit pattern
   for madd16 (pairwise products, signed 16 bits: every weight below
   32768, as for every sigma >= 0.8), else one at a time through mulw. */
typedef struct ambs__blur_k {
    int terms, madd, weight[2 * AMBS_MAX_BLUR_RADIUS + 2];
    int pair[AMBS_MAX_BLUR_RADIUS + 1];
    /* along a row (madd): taps 2m, 2m + 1 and 2m - 1, 2m as 32-bit pairs */
    int even[AMBS_MAX_BLUR_RADIUS + 1], odd[AMBS_MAX_BLUR_RADIUS + 1];
    ptrdiff_t tap[2 * AMBS_MAX_BLUR_RADIUS + 1], twin[2 * AMBS_MAX_BLUR_RADIUS + 1]; /* -1: none */
    /* depth-aware: where each term's depth taps are */
    ptrdiff_t dtap[2 * AMBS_MAX_BLUR_RADIUS + 1], dtwin[2 * AMBS_MAX_BLUR_RADIUS + 1];
    /* tap i (0..2R) of the block at p: p + at[i], its depth dp + dat[i];
       at[0] = dat[0] = 0. Along a row: i; down the columns: i rows, or,
       where the taps reach past the top or bottom row, the clamped rows */
    ptrdiff_t at[2 * AMBS_MAX_BLUR_RADIUS + 1], dat[2 * AMBS_MAX_BLUR_RADIUS + 1];
    ptrdiff_t step, dstep;
    int radius, tolerance, symmetric;
    const struct ambs__blur_kept_tables *kept; /* depth-aware, symmetric, madd: the pass's; else NULL */
    struct ambs__blur_swept *swept;            /* the vertical pass's, else NULL */
} ambs__blur_k;

/* A depth-aware, symmetric, madd plan's kept weights by which taps are
   kept, for the kept kernel's lookups: of terms 2g and 2g + 1 off the
   centre (bit 0: term 2g's tap, 1: its twin, 2 and 3: term 2g + 1's),
   low and high bytes (AMBS__TABLE8); of terms 6g .. 6g + 5 by which of
   their taps, or of their twins, are kept (bit i: term 6g + i's;
   AMBS__TABLE64). One a pass (2.4 KB), which the border rows' copies of
   its kernel share. */
typedef struct ambs__blur_kept_tables {
    unsigned char two_lo[AMBS_MAX_BLUR_RADIUS / 2][16], two_hi[AMBS_MAX_BLUR_RADIUS / 2][16];
    unsigned short six[(AMBS_MAX_BLUR_RADIUS + 5) / 6][64];
} ambs__blur_kept_tables;

/* The vertical pass, row after row: for each block of the row (the first
   AMBS__SWEPT_BLOCKS), the last row, up to upto, that holds a value
   below 255 there (shaded), and (depth-aware) the last whose depths step
   from the row above by more than floor(tolerance / R) in some lane
   (stepped). Where no row of the window is shaded, the result is 255;
   where no step lies inside it, every tap lies within R such steps of
   the centre, so none crosses an edge. Both are found a row at a time
   for all the row's blocks (ambs__v_blur_sweep), in one tight loop: a
   block reads one new row and tests it once, not 2R + 1. */
enum { AMBS__SWEPT_BLOCKS = 512 };

/* The radii whose kept block AVX-512 (AMBS__TABLE64) compiles with the
   radius a constant (ambs__v_blur_block_kept, ambs__v_blur_span_along):
   sigma 2's Gaussian (the default) and box (LOW's) */
#define AMBS__CONSTANT_RADII(X) X(6) X(3)
typedef struct ambs__blur_swept {
    int row;   /* the row being blurred */
    int upto;  /* the rows known up to here */
    int shaded[AMBS__SWEPT_BLOCKS], stepped[AMBS__SWEPT_BLOCKS];
} ambs__blur_swept;

/* The terms' offsets from the taps' (k->at, k->dat). */
static void ambs__blur_k_terms(ambs__blur_k *k)
{
    int r = k->radius, t;
    for (t = 0; t < k->terms; ++t) {
        k->tap[t] = k->at[t];
        k->twin[t] = k->symmetric && t < r ? k->at[2 * r - t] : -1;
        k->dtap[t] = k->dat[t];
        k->dtwin[t] = k->symmetric && t < r ? k->dat[2 * r - t] : -1;
    }
}

static void ambs__blur_k_init(ambs__blur_k *k, const ambs_blur_plan *plan, int symmetric, ptrdiff_t step,
                              ptrdiff_t dstep, ambs__blur_kept_tables *kept)
{
    int r = plan->radius, t;
    k->radius = r;
    k->swept = NULL;
    k->step = step;
    k->dstep = dstep;
    k->symmetric = symmetric;
    k->tolerance = plan->tolerance_levels;
    k->terms = symmetric ? r + 1 : 2 * r + 1;
    k->madd = 1;
    for (t = 0; t < k->terms; ++t) {
        k->weight[t] = plan->weight[t];
        k->madd &= plan->weight[t] < 32768;
    }
    for (t = 0; t <= 2 * r; ++t) {
        k->at[t] = t * step;
        k->dat[t] = t * dstep;
    }
    ambs__blur_k_terms(k);
    k->weight[k->terms] = 0; /* an odd count pairs the last term with nothing */
    for (t = 0; t < k->terms; t += 2)
        k->pair[t / 2] = (int)((unsigned)k->weight[t] | ((unsigned)k->weight[t + 1] << 16));
    k->kept = symmetric && k->madd && plan->depth_aware ? kept : NULL; /* the plans that read them */
    for (t = 0; k->kept && t < r; t += 2) {
        /* below 65536 - the centre's weight: 16 bits */
        const unsigned w0 = (unsigned)k->weight[t], w1 = t + 1 < r ? (unsigned)k->weight[t + 1] : 0u;
        unsigned code;
        for (code = 0; code < 16; ++code) {
            const unsigned sum = (code & 1) * w0 + (code >> 1 & 1) * w0 + (code >> 2 & 1) * w1 + (code >> 3) * w1;
            kept->two_lo[t / 2][code] = (unsigned char)(sum & 255);
            kept->two_hi[t / 2][code] = (unsigned char)(sum >> 8);
        }
    }
    for (t = 0; k->kept && t < r; t += 6) { /* each code from the one without its top bit */
        unsigned short *six = kept->six[t / 6];
        unsigned code, i;
        six[0] = 0;
        for (i = 0; i < 6; ++i)
            for (code = 0; code < 1u << i; ++code) /* below 65536 - the centre's weight: 16 bits */
                six[code | 1u << i] = (unsigned short)(six[code] + (t + (int)i < r ? (unsigned)k->weight[t + (int)i] : 0u));
    }
    for (t = 0; t <= r; ++t) { /* the taps' own weights, q_{-1} = q_{2R+1} = 0 */
        unsigned before = t > 0 ? (unsigned)plan->weight[2 * t - 1] : 0u;
        unsigned after = 2 * t + 1 <= 2 * r ? (unsigned)plan->weight[2 * t + 1] : 0u;
        k->even[t] = (int)((unsigned)plan->weight[2 * t] | (after << 16));
        k->odd[t] = (int)(before | ((unsigned)plan->weight[2 * t] << 16));
    }
}

/* Whether n bytes at p are all 255, byte by byte: a row shorter than a
   vector block, or a build without kernels (ambs__unshaded). */
static int ambs__unshaded_bytes(const unsigned char *p, int n)
{
    int x;
    for (x = 0; x < n; ++x)
        if (p[x] != 255) return 0;
    return 1;
}

/* A block's flags along a row (ambs__v_blur_flags_along), bits */
enum { AMBS__ALONG_FLAT = 1, AMBS__ALONG_EDGE = 2 };

#endif /* !AMBS__T */
#ifdef AMBS__T /* ---- the blur kernel, once per target ---- */

#define ambs__v_absdiff AMBS__V(absdiff)
/* |a - b| a byte */
static AMBS__ATTR ambs__v_V8 ambs__v_absdiff(ambs__v_V8 a, ambs__v_V8 b)
{
    return ambs__v_max_u8(ambs__v_subs_u8(a, b), ambs__v_subs_u8(b, a));
}

#define ambs__v_blur_madd AMBS__V(blur_madd)
/* two terms side by side into the sums a[0..3], their weights paired in w
   (madd16: pairwise 16-bit products) */
static AMBS__ATTR void ambs__v_blur_madd(ambs__v_V32 *a, ambs__v_V16 lo, ambs__v_V16 hi, ambs__v_V16 lo2,
                                         ambs__v_V16 hi2, ambs__v_V32 w)
{
    a[0] = ambs__v_add32(a[0], ambs__v_madd16(ambs__v_zip16_lo(lo, lo2), w));
    a[1] = ambs__v_add32(a[1], ambs__v_madd16(ambs__v_zip16_hi(lo, lo2), w));
    a[2] = ambs__v_add32(a[2], ambs__v_madd16(ambs__v_zip16_lo(hi, hi2), w));
    a[3] = ambs__v_add32(a[3], ambs__v_madd16(ambs__v_zip16_hi(hi, hi2), w));
}

#define ambs__v_blur_mulw AMBS__V(blur_mulw)
/* one term of weight w (below 65536) into the sums a[0..3] */
static AMBS__ATTR void ambs__v_blur_mulw(ambs__v_V32 *a, ambs__v_V16 lo, ambs__v_V16 hi, ambs__v_V16 w)
{
    a[0] = ambs__v_add32(a[0], ambs__v_mulw_lo(lo, w));
    a[1] = ambs__v_add32(a[1], ambs__v_mulw_hi(lo, w));
    a[2] = ambs__v_add32(a[2], ambs__v_mulw_lo(hi, w));
    a[3] = ambs__v_add32(a[3], ambs__v_mulw_hi(hi, w));
}

#define ambs__v_blur_term AMBS__V(blur_term)
/* term t of the block at p, both halves of its lanes widened */
static AMBS__ATTR void ambs__v_blur_term(const ambs__blur_k *k, const unsigned char *p, int t, ambs__v_V16 *lo,
                                         ambs__v_V16 *hi)
{
    ambs__v_V8 v = ambs__v_load(p + k->tap[t]);
    *lo = ambs__v_lo16(v);
    *hi = ambs__v_hi16(v);
    if (k->twin[t] >= 0) {
        ambs__v_V8 u = ambs__v_load(p + k->twin[t]);
        *lo = ambs__v_add16(*lo, ambs__v_lo16(u));
        *hi = ambs__v_add16(*hi, ambs__v_hi16(u));
    }
}

#define ambs__v_blur_tap_kept AMBS__V(blur_tap_kept)
/* A tap's value where its depth d (at dp) lies within the tolerance of
   the centre's depth c, else 0: kept where c - tol <= d <= c + tol,
   clamped to 0..255, that is (d - lo) mod 256 <= range with lo and lo +
   range those bounds; and code added to *m where kept (1 for a count of
   the kept taps, or a bit of a table's index, ambs__v_blur_kept_weights).
   Forced inline, as the kept kernel's other helpers: gcc -O2 called them,
   their results through memory (a quarter of the depth-aware blur's time) */
static AMBS__INLINE AMBS__ATTR ambs__v_V8 ambs__v_blur_tap_kept(const unsigned char *p, const unsigned char *dp,
                                                                ambs__v_V8 lo_d, ambs__v_V8 range, ambs__v_V8 code,
                                                                ambs__v_V8 *m)
{
    const ambs__v_M keep = ambs__v_le8(ambs__v_sub8(ambs__v_load(dp), lo_d), range);
    *m = ambs__v_add_where(*m, keep, code);
    return ambs__v_add_where(ambs__v_zero(), keep, ambs__v_load(p));
}

#define ambs__v_blur_twins_kept AMBS__V(blur_twins_kept)
/* term t (off the centre, with a twin) of the block at p over its kept
   taps, widened; in *m their codes */
static AMBS__INLINE AMBS__ATTR void ambs__v_blur_twins_kept(const ambs__blur_k *k, const unsigned char *p, int t,
                                                            const unsigned char *dp, ambs__v_V8 lo_d,
                                                            ambs__v_V8 range, ambs__v_V8 code, ambs__v_V8 twin_code,
                                                            ambs__v_V16 *lo, ambs__v_V16 *hi, ambs__v_V8 *m)
{
    const ambs__v_V8 v = ambs__v_blur_tap_kept(p + k->tap[t], dp + k->dtap[t], lo_d, range, code, m);
    const ambs__v_V8 u = ambs__v_blur_tap_kept(p + k->twin[t], dp + k->dtwin[t], lo_d, range, twin_code, m);
    *lo = ambs__v_add16(ambs__v_lo16(v), ambs__v_lo16(u));
    *hi = ambs__v_add16(ambs__v_hi16(v), ambs__v_hi16(u));
}

#define ambs__v_blur_term_kept AMBS__V(blur_term_kept)
/* any term t over its kept taps, widened, and in *m how many those are;
   the centre (term R, whose own depth it is) always kept and counted by
   the caller, so 0 here */
static AMBS__INLINE AMBS__ATTR void ambs__v_blur_term_kept(const ambs__blur_k *k, const unsigned char *p, int t,
                                                           const unsigned char *dp, ambs__v_V8 lo_d,
                                                           ambs__v_V8 range, ambs__v_V16 *lo, ambs__v_V16 *hi,
                                                           ambs__v_V8 *m)
{
    const ambs__v_V8 one = ambs__v_splat8(1);
    ambs__v_V8 v;
    *m = ambs__v_zero();
    if (t == k->radius) {
        ambs__v_blur_term(k, p, t, lo, hi);
        return;
    }
    if (k->twin[t] >= 0) {
        ambs__v_blur_twins_kept(k, p, t, dp, lo_d, range, one, one, lo, hi, m);
        return;
    }
    v = ambs__v_blur_tap_kept(p + k->tap[t], dp + k->dtap[t], lo_d, range, one, m);
    *lo = ambs__v_lo16(v);
    *hi = ambs__v_hi16(v);
}

#define ambs__v_blur_divide AMBS__V(blur_divide)
/* (2 s + q) / (2 q) per lane, exactly (the depth-aware rounding; s <=
   255 q, 0 < q <= 65536), that is r = floor(x + 1/2), x = s / q; s and q
   are floats exactly (below 2^24). */
static AMBS__ATTR ambs__v_V32 ambs__v_blur_divide(ambs__v_V32 s, ambs__v_V32 q)
{
    const ambs__v_VF sf = ambs__v_i2f(s), qf = ambs__v_i2f(q);
#if AMBS__DIVF
    /* IEEE division, rounding to nearest: d, the float nearest x, is
       within half an ulp of it, at most 2^-17 (x <= 255). Where x + 1/2
       is an integer, x = n - 1/2 is a float, and d = x. Elsewhere x + 1/2
       is at least 1 / (2 q) from every integer, more than 2^-17 (q =
       65536 divides exactly), so d + 1/2 lies between the same two
       integers, and its rounding keeps it there: for d >= 1/2 it is exact
       within d's binade, and rounds only at a power of 2 it reaches (that
       integer is r then); below 1/2, x <= 1/2 - 1 / (2 q), so it rounds
       to below 1. It truncates to r. */
    return ambs__v_f2i(ambs__v_addf(ambs__v_divf(sf, qf), ambs__v_splatf(0.5f)));
#else
    /* the target's quick reciprocal of q (relative error below 2^-11,
       so s / q within 255 * 2^-11 < 1/4): e = trunc(s / q + 3/4) in
       floats is r or r + 1 (never less: the quarter's bias), and it is
       r + 1 exactly where 2 (e q - s) > q; e q - s and the test are
       exact integers (e <= 256, so e q <= 2^24), so one step down makes
       it exact */
    ambs__v_VF e =
        ambs__v_i2f(ambs__v_f2i(ambs__v_addf(ambs__v_mulf(sf, ambs__v_recipf(qf)), ambs__v_splatf(0.75f))));
    ambs__v_VF err = ambs__v_subf(ambs__v_mulf(e, qf), sf);
    err = ambs__v_addf(err, err);
    return ambs__v_f2i(ambs__v_subf_where(e, ambs__v_gtf(err, qf), ambs__v_splatf(1.0f)));
#endif
}

#define ambs__v_blur_kept_weights AMBS__V(blur_kept_weights)
/* The kept weights of terms t and t + 1, from which of their taps are
   kept (m term t's, m2 term t + 1's): with a table lookup (AMBS__TABLE8;
   codes 1, 2 and 4, 8) k->kept's two_lo and two_hi entries into the 16-bit
   sums w16 (lo16 and hi16 order; below 65536 less the centre's weight);
   else (codes 1: counts) the counts times the terms' weights into q */
static AMBS__INLINE AMBS__ATTR void ambs__v_blur_kept_weights(const ambs__blur_k *k, int t, ambs__v_V8 m,
                                                              ambs__v_V8 m2, ambs__v_V16 *w16, ambs__v_V32 *q)
{
#if AMBS__TABLE8
    const ambs__v_V8 i = ambs__v_add8(m, m2);
    const ambs__v_V8 l = ambs__v_lookup8(ambs__v_table8(k->kept->two_lo[t / 2]), i);
    const ambs__v_V8 h = ambs__v_lookup8(ambs__v_table8(k->kept->two_hi[t / 2]), i);
    w16[0] = ambs__v_add16(w16[0], ambs__v_zip8_lo(l, h));
    w16[1] = ambs__v_add16(w16[1], ambs__v_zip8_hi(l, h));
    (void)q;
#else
    ambs__v_blur_madd(q, ambs__v_lo16(m), ambs__v_hi16(m), ambs__v_lo16(m2), ambs__v_hi16(m2),
                      ambs__v_splat32(k->pair[t / 2]));
    (void)w16;
#endif
}

#define ambs__v_blur_add_w16 AMBS__V(blur_add_w16)
/* the table lookups' 16-bit kept weights w16 (lo16 and hi16 order) into
   the 32-bit sums q[0..3] */
static AMBS__INLINE AMBS__ATTR void ambs__v_blur_add_w16(ambs__v_V32 *q, const ambs__v_V16 *w16)
{
    q[0] = ambs__v_add32(q[0], ambs__v_lo32(w16[0]));
    q[1] = ambs__v_add32(q[1], ambs__v_hi32(w16[0]));
    q[2] = ambs__v_add32(q[2], ambs__v_lo32(w16[1]));
    q[3] = ambs__v_add32(q[3], ambs__v_hi32(w16[1]));
}

#if AMBS__TABLE64
#define ambs__v_blur_kept64 AMBS__V(blur_kept64)
/* The kept weights of a table's six terms (k->kept->six[g]) by the
   codes of their kept taps and of their kept twins, added to the 16-bit
   sums w16 (lo16 and hi16 order) */
static AMBS__INLINE AMBS__ATTR void ambs__v_blur_kept64(const ambs__blur_k *k, int g, ambs__v_V8 taps,
                                                        ambs__v_V8 twins, ambs__v_V16 *w16)
{
    const ambs__v_V16 t0 = ambs__v_load16(k->kept->six[g]), t1 = ambs__v_load16(k->kept->six[g] + 32);
    w16[0] = ambs__v_add16(w16[0], ambs__v_add16(ambs__v_lookup64_16(t0, t1, ambs__v_lo16(taps)),
                                                 ambs__v_lookup64_16(t0, t1, ambs__v_lo16(twins))));
    w16[1] = ambs__v_add16(w16[1], ambs__v_add16(ambs__v_lookup64_16(t0, t1, ambs__v_hi16(taps)),
                                                 ambs__v_lookup64_16(t0, t1, ambs__v_hi16(twins))));
}

#define ambs__v_blur_madd_twins AMBS__V(blur_madd_twins)
/* Two terms, their taps' bytes v0, v1 and their twins' u0, u1 (kept or
   0), into the sums a[0..3] (w: their weights paired): each tap beside
   its twin (zip8) and two terms' pairs side by side (zip16), so that one
   pairsum8 adds each tap to its twin and one madd16 weighs both terms: a
   term two shuffles fewer than widening each tap (ambs__v_lo16,
   ambs__v_hi16) and adding, a kept block 4 % faster along a row, 2 %
   down the columns. */
static AMBS__INLINE AMBS__ATTR void ambs__v_blur_madd_twins(ambs__v_V32 *a, ambs__v_V8 v0, ambs__v_V8 u0, ambs__v_V8 v1,
                                                            ambs__v_V8 u1, ambs__v_V32 w)
{
    const ambs__v_V8 lo0 = ambs__v_zip8_lo(v0, u0), hi0 = ambs__v_zip8_hi(v0, u0);
    const ambs__v_V8 lo1 = ambs__v_zip8_lo(v1, u1), hi1 = ambs__v_zip8_hi(v1, u1);
    a[0] = ambs__v_add32(a[0], ambs__v_madd16(ambs__v_pairsum8(ambs__v_zip16_lo(lo0, lo1)), w));
    a[1] = ambs__v_add32(a[1], ambs__v_madd16(ambs__v_pairsum8(ambs__v_zip16_hi(lo0, lo1)), w));
    a[2] = ambs__v_add32(a[2], ambs__v_madd16(ambs__v_pairsum8(ambs__v_zip16_lo(hi0, hi1)), w));
    a[3] = ambs__v_add32(a[3], ambs__v_madd16(ambs__v_pairsum8(ambs__v_zip16_hi(hi0, hi1)), w));
}
#endif

#define ambs__v_blur_block_kept_r AMBS__V(blur_block_kept_r)
/* A block whose taps may cross a depth edge: the sums of the kept taps
   and of their weights, then the division; the block's 8-bit results.
   r is k->radius, and along whether its taps lie side by side (tap i at
   p + i, its depth at dp + i): the callers pass both as constants where
   they can, so that the compiler unrolls the taps and folds their
   offsets (with the 64-entry tables, about 8 % of a kept block's time
   along a row on AVX-512). A symmetric plan (madd) takes its terms off
   the centre with their twins: with AMBS__TABLE64 one at a time, bit
   t % 6 of two codes (the taps', the twins') looking up six terms' kept
   weights at once; else two at a time (codes 1, 2 and 4, 8 for the
   table); any other plan term by term, counting. */
static AMBS__INLINE AMBS__ATTR ambs__v_V8 ambs__v_blur_block_kept_r(const ambs__blur_k *k, const unsigned char *p,
                                                                    const unsigned char *dp, const int r,
                                                                    const int along)
{
    const ambs__v_V8 c = ambs__v_load(dp + (along ? r : k->dtap[r])), tol = ambs__v_splat8(k->tolerance);
    const ambs__v_V8 full = ambs__v_splat8(255), lo_d = ambs__v_subs_u8(c, tol);
    const ambs__v_V8 range = ambs__v_sub8(ambs__v_sub8(full, ambs__v_subs_u8(ambs__v_sub8(full, c), tol)), lo_d);
    const ambs__v_V8 one = ambs__v_splat8(1), two = ambs__v_splat8(AMBS__TABLE8 ? 2 : 1);
    const ambs__v_V8 four = ambs__v_splat8(AMBS__TABLE8 ? 4 : 1), eight = ambs__v_splat8(AMBS__TABLE8 ? 8 : 1);
    const ambs__v_V16 z16 = ambs__v_splat16(0);
    ambs__v_V32 a[4], q[4];
    ambs__v_V16 lo, hi, lo2, hi2, w16[2];
    ambs__v_V8 m = ambs__v_zero(), m2 = ambs__v_zero();
    int t;
    a[0] = a[1] = a[2] = a[3] = ambs__v_splat32(0);
    q[0] = q[1] = q[2] = q[3] = ambs__v_splat32(k->weight[r]); /* the centre's, always kept */
    w16[0] = w16[1] = z16;
#if AMBS__TABLE64
    if (k->madd && k->symmetric) {
        ambs__v_V8 taps = ambs__v_zero(), twins = ambs__v_zero(), v_t[2], u_t[2];
#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 8)
#pragma GCC unroll 6 /* whole at AMBS__CONSTANT_RADII, all <= 6 (else gcc -O2 kept r = 6 a loop: 12-30 % slower) */
#endif
        for (t = 0; t < r; ++t) {
            const ambs__v_V8 bit = ambs__v_splat8(1 << (t % 6));
            const ambs__v_V8 v = ambs__v_blur_tap_kept(p + (along ? t : k->tap[t]), dp + (along ? t : k->dtap[t]),
                                                       lo_d, range, bit, &taps);
            const ambs__v_V8 u = ambs__v_blur_tap_kept(p + (along ? 2 * r - t : k->twin[t]),
                                                       dp + (along ? 2 * r - t : k->dtwin[t]), lo_d, range, bit, &twins);
            v_t[t & 1] = v;
            u_t[t & 1] = u;
            if (t & 1) ambs__v_blur_madd_twins(a, v_t[0], u_t[0], v_t[1], u_t[1], ambs__v_splat32(k->pair[t / 2]));
            if (t % 6 == 5 || t == r - 1) { /* a table's last term */
                ambs__v_blur_kept64(k, t / 6, taps, twins, w16);
                taps = twins = ambs__v_zero();
            }
        }
        { /* the centre (no twin), with term R - 1 where R is odd */
            const ambs__v_V8 centre = ambs__v_load(p + (along ? r : k->tap[r])), z = ambs__v_zero();
            if (r & 1)
                ambs__v_blur_madd_twins(a, v_t[0], u_t[0], centre, z, ambs__v_splat32(k->pair[r / 2]));
            else
                ambs__v_blur_madd_twins(a, centre, z, z, z, ambs__v_splat32(k->pair[r / 2]));
        }
        ambs__v_blur_add_w16(q, w16);
    } else
#endif
    if (k->madd && k->symmetric) {
        for (t = 0; t + 2 <= r; t += 2) {
            m = m2 = ambs__v_zero();
            ambs__v_blur_twins_kept(k, p, t, dp, lo_d, range, one, two, &lo, &hi, &m);
            ambs__v_blur_twins_kept(k, p, t + 1, dp, lo_d, range, four, eight, &lo2, &hi2, &m2);
            ambs__v_blur_madd(a, lo, hi, lo2, hi2, ambs__v_splat32(k->pair[t / 2]));
            ambs__v_blur_kept_weights(k, t, m, m2, w16, q);
        }
        ambs__v_blur_term(k, p, r, &lo2, &hi2); /* the centre, and term R - 1 where R is odd */
        if (t < r) {
            m = ambs__v_zero();
            ambs__v_blur_twins_kept(k, p, t, dp, lo_d, range, one, two, &lo, &hi, &m);
            ambs__v_blur_madd(a, lo, hi, lo2, hi2, ambs__v_splat32(k->pair[t / 2]));
            ambs__v_blur_kept_weights(k, t, m, ambs__v_zero(), w16, q);
        } else {
            ambs__v_blur_madd(a, lo2, hi2, z16, z16, ambs__v_splat32(k->pair[t / 2]));
        }
#if AMBS__TABLE8
        ambs__v_blur_add_w16(q, w16);
#endif
    } else if (k->madd) {
        for (t = 0; t < k->terms; t += 2) {
            const ambs__v_V32 w = ambs__v_splat32(k->pair[t / 2]);
            ambs__v_blur_term_kept(k, p, t, dp, lo_d, range, &lo, &hi, &m);
            if (t + 1 < k->terms)
                ambs__v_blur_term_kept(k, p, t + 1, dp, lo_d, range, &lo2, &hi2, &m2);
            else /* past the last: nothing (its weight is 0) */
                lo2 = hi2 = z16, m2 = ambs__v_zero();
            ambs__v_blur_madd(a, lo, hi, lo2, hi2, w);
            ambs__v_blur_madd(q, ambs__v_lo16(m), ambs__v_hi16(m), ambs__v_lo16(m2), ambs__v_hi16(m2), w);
        }
    } else {
        for (t = 0; t < k->terms; ++t) {
            const ambs__v_V16 w = ambs__v_splat16(k->weight[t]);
            ambs__v_blur_term_kept(k, p, t, dp, lo_d, range, &lo, &hi, &m);
            ambs__v_blur_mulw(a, lo, hi, w);
            if (t != r) ambs__v_blur_mulw(q, ambs__v_lo16(m), ambs__v_hi16(m), w);
        }
    }
    return ambs__v_pack16(ambs__v_pack32(ambs__v_blur_divide(a[0], q[0]), ambs__v_blur_divide(a[1], q[1])),
                          ambs__v_pack32(ambs__v_blur_divide(a[2], q[2]), ambs__v_blur_divide(a[3], q[3])));
}

#define ambs__v_blur_block_kept AMBS__V(blur_block_kept)
/* ambs__v_blur_block_kept_r out of line, so that the plain blur's loop
   stays as tight as without it; with AMBS__TABLE64 AMBS__CONSTANT_RADII
   compiled as constants */
static AMBS__NOINLINE AMBS__ATTR ambs__v_V8 ambs__v_blur_block_kept(const ambs__blur_k *k, const unsigned char *p,
                                                                    const unsigned char *dp)
{
#if AMBS__TABLE64
#define AMBS__KEPT_AT(n) if (k->radius == n) return ambs__v_blur_block_kept_r(k, p, dp, n, 0);
    AMBS__CONSTANT_RADII(AMBS__KEPT_AT)
#undef AMBS__KEPT_AT
#endif
    return ambs__v_blur_block_kept_r(k, p, dp, k->radius, 0);
}

#define ambs__v_blur_crosses AMBS__V(blur_crosses)
/* Down the columns, depth-aware: whether a tap of the block may lie
   across a depth edge (a depth step in its window, ambs__blur_swept; past
   the swept blocks, and near the top and bottom rows, a lane's depths
   more than tolerance apart). */
static AMBS__ATTR int ambs__v_blur_crosses(const ambs__blur_k *k, const unsigned char *dfirst, int x, int block)
{
    ambs__v_V8 dmin, dmax;
    int t;
    if (k->swept && block < AMBS__SWEPT_BLOCKS) return k->swept->stepped[block] > k->swept->row - k->radius;
    dmin = dmax = ambs__v_load(dfirst + x);
    for (t = 1; t <= 2 * k->radius; ++t) {
        const ambs__v_V8 d = ambs__v_load(dfirst + x + k->dat[t]);
        dmin = ambs__v_min_u8(dmin, d);
        dmax = ambs__v_max_u8(dmax, d);
    }
    return !ambs__v_allzero(ambs__v_subs_u8(ambs__v_subs_u8(dmax, dmin), ambs__v_splat8(k->tolerance)));
}

#define ambs__v_blur_along AMBS__V(blur_along)
/* A block of the horizontal pass (madd): its taps lie side by side, so
   the 16-bit pair of bytes 2i, 2i + 1 of the load at p + 2m holds taps
   2m, 2m + 1 of pixel 2i and taps 2m - 1, 2m of pixel 2i + 1, each a
   madd16 of that one load: R + 1 loads and no terms to interleave (the
   vertical pass pairs rows with zips) */
static AMBS__ATTR ambs__v_V8 ambs__v_blur_along(const ambs__blur_k *k, const unsigned char *p)
{
    ambs__v_V32 even_lo = ambs__v_splat32(32768), even_hi = even_lo, odd_lo = even_lo, odd_hi = even_lo;
    int m;
    for (m = 0; m <= k->radius; ++m) {
        const ambs__v_V8 v = ambs__v_load(p + 2 * m);
        const ambs__v_V16 lo = ambs__v_lo16(v), hi = ambs__v_hi16(v);
        const ambs__v_V32 we = ambs__v_splat32(k->even[m]), wo = ambs__v_splat32(k->odd[m]);
        even_lo = ambs__v_add32(even_lo, ambs__v_madd16(lo, we));
        odd_lo = ambs__v_add32(odd_lo, ambs__v_madd16(lo, wo));
        even_hi = ambs__v_add32(even_hi, ambs__v_madd16(hi, we));
        odd_hi = ambs__v_add32(odd_hi, ambs__v_madd16(hi, wo));
    }
    return ambs__v_pack16(ambs__v_merge_hi16(even_lo, odd_lo), ambs__v_merge_hi16(even_hi, odd_hi));
}

#define ambs__v_unshaded AMBS__V(unshaded)
/* Whether the n bytes at p are all 255 (nothing shaded there): four
   blocks a test, so that a row of them costs little more than its loads,
   and a shaded one stops at its first shaded blocks; fewer than a block
   byte by byte */
static AMBS__ATTR int ambs__v_unshaded(const unsigned char *p, int n)
{
    const ambs__v_V8 full = ambs__v_splat8(255);
    int x;
    if (n < AMBS__LANES) return ambs__unshaded_bytes(p, n);
    for (x = 0; x + 4 * AMBS__LANES <= n; x += 4 * AMBS__LANES) {
        const ambs__v_V8 m = ambs__v_min_u8(ambs__v_min_u8(ambs__v_load(p + x), ambs__v_load(p + x + AMBS__LANES)),
                                            ambs__v_min_u8(ambs__v_load(p + x + 2 * AMBS__LANES),
                                                           ambs__v_load(p + x + 3 * AMBS__LANES)));
        if (!ambs__v_allzero(ambs__v_subs_u8(full, m))) return 0;
    }
    for (; x < n; x += AMBS__LANES) {
        if (x + AMBS__LANES > n) x = n - AMBS__LANES; /* the last block overlaps the one before */
        if (!ambs__v_allzero(ambs__v_subs_u8(full, ambs__v_load(p + x)))) return 0;
    }
    return 1;
}

#define ambs__v_block_at AMBS__V(block_at)
/* A span's blocks lie AMBS__LANES apart from its first, the last one
   moved back to end at the span's end (overlapping the one before); a
   span narrower than a block has none (the callers' scalar pixels). */
static AMBS__ATTR int ambs__v_block_at(int x, int x1) { return x + AMBS__LANES > x1 ? x1 - AMBS__LANES : x; }

#define ambs__v_block_lead AMBS__V(block_lead)
/* Down the columns, how far a span's second block lies from its first:
   at the first address after first + x that is a multiple of AMBS__LANES,
   where the rows lie a whole number of vectors apart (so every row's
   blocks fall alike, as the sweep's records need), else a block on. The
   blocks between the first and the last then load the source's taps
   (and the depths, where their map lies alike) each from one cache
   line: with malloc's 16-byte alignment every load of a block's 2R + 1
   taps crossed two, and a depth-aware block cost 5.2 ns more, a plain
   one 1.3 (AVX-512, the maps in cache). The price is one block more a
   row, so not for spans under two blocks, which it would not help. */
static AMBS__ATTR int ambs__v_block_lead(const ambs__blur_k *k, const unsigned char *first, int x, int x1)
{
    const int off = (int)((uintptr_t)(first + x) % AMBS__LANES);
    return off && k->step % AMBS__LANES == 0 && x1 - x >= 2 * AMBS__LANES ? AMBS__LANES - off : AMBS__LANES;
}

#define ambs__v_blur_sweep AMBS__V(blur_sweep)
/* The vertical pass's shaded rows and depth steps (ambs__blur_swept) of
   the rows new to row y's window, for the blocks the span [x, x1) has (a
   block wide at least, the second lead bytes on, ambs__v_block_lead's
   as the span passes it, the last ambs__v_block_at): the window's top
   row at first (a row k->step bytes), its depths at dfirst (NULL: plain).
   The sweep goes on from the last row swept, or, where that lies above
   the window (rows skipped), from the window's top: a row recorded
   before it lies above the window then (a step counts from the window's
   second row, the first whose row above is inside). */
static AMBS__ATTR void ambs__v_blur_sweep(const ambs__blur_k *k, const unsigned char *first, const unsigned char *dfirst,
                                          int x, int x1, const int lead)
{
    ambs__blur_swept *const sw = k->swept;
    const int r = k->radius, y = sw->row;
    const ambs__v_V8 full = ambs__v_splat8(255), lim = ambs__v_splat8(k->tolerance / r);
    const ptrdiff_t step = k->step, dstep = k->dstep;
    int row = sw->upto + 1 > y - r ? sw->upto + 1 : y - r, block, at, next;
    for (; row <= y + r; ++row) {
        const unsigned char *v = first + (ptrdiff_t)(row - y + r) * step;
        /* the depths: not for the window's top row, whose row above lies outside it */
        const unsigned char *d1 = dfirst && row > y - r ? dfirst + (ptrdiff_t)(row - y + r) * dstep : NULL;
        for (at = x, block = 0, next = lead; at < x1 && block < AMBS__SWEPT_BLOCKS; at += next, next = AMBS__LANES, ++block) {
            at = ambs__v_block_at(at, x1);
            if (!ambs__v_allzero(ambs__v_subs_u8(full, ambs__v_load(v + at)))) sw->shaded[block] = row;
            if (d1 && !ambs__v_allzero(ambs__v_subs_u8(
                          ambs__v_absdiff(ambs__v_load(d1 + at), ambs__v_load(d1 - dstep + at)), lim)))
                sw->stepped[block] = row;
        }
    }
    sw->upto = y + r;
}

#define ambs__v_blur_block AMBS__V(blur_block)
/* the plain blur of the block at p, term by term */
static AMBS__INLINE AMBS__ATTR ambs__v_V8 ambs__v_blur_block(const ambs__blur_k *k, const unsigned char *p)
{
    ambs__v_V32 a[4];
    ambs__v_V16 lo, hi, lo2, hi2;
    int t;
    a[0] = a[1] = a[2] = a[3] = ambs__v_splat32(32768); /* the rounding half */
    if (k->madd)
        for (t = 0; t < k->terms; t += 2) {
            const ambs__v_V32 w = ambs__v_splat32(k->pair[t / 2]);
            ambs__v_blur_term(k, p, t, &lo, &hi);
            if (t + 1 < k->terms)
                ambs__v_blur_term(k, p, t + 1, &lo2, &hi2);
            else /* past the last: nothing (its weight is 0) */
                lo2 = hi2 = ambs__v_splat16(0);
            ambs__v_blur_madd(a, lo, hi, lo2, hi2, w);
        }
    else
        for (t = 0; t < k->terms; ++t) {
            const ambs__v_V16 w = ambs__v_splat16(k->weight[t]);
            ambs__v_blur_term(k, p, t, &lo, &hi);
            ambs__v_blur_mulw(a, lo, hi, w);
        }
    return ambs__v_pack16(ambs__v_pack32(ambs__v_shr32_16(a[0]), ambs__v_shr32_16(a[1])),
                          ambs__v_pack32(ambs__v_shr32_16(a[2]), ambs__v_shr32_16(a[3])));
}

#define ambs__v_blur_flags_along AMBS__V(blur_flags_along)
/* Along a row, for the next 64 blocks from x on (as the span steps
   them, ambs__v_block_at; the span is a block wide at least):
   AMBS__ALONG_FLAT where every tap is 255 (the result is 255), and
   AMBS__ALONG_EDGE where (depth-aware: dfirst) a depth the block reads
   lies more than tolerance / 2 from its first, so that a tap may cross
   an edge (a flat block may have both: 255 wins); a few loads hold a
   block's taps side by side. One tight loop ahead of the blocks, whose
   tests set the bits without branching on them: a branch that skipped
   a flat block's depth test mispredicted wherever a row turned from
   flat to shaded, 12 % of the plain pass along the rows and 8 % of the
   depth-aware one (which now tests the depths of flat blocks too). */
static AMBS__ATTR void ambs__v_blur_flags_along(const ambs__blur_k *k, const unsigned char *first,
                                                const unsigned char *dfirst, int x, int x1, unsigned char *flags)
{
    const ambs__v_V8 full = ambs__v_splat8(255), lim = ambs__v_splat8(k->tolerance / 2);
    const ptrdiff_t span = 2 * (ptrdiff_t)k->radius; /* a block's taps: [p, p + span + LANES) */
    ptrdiff_t o;
    int b;
    for (b = 0; b < 64 && x < x1; ++b, x += AMBS__LANES) {
        const unsigned char *p, *d;
        ambs__v_V8 m, dmin, dmax, d0;
        x = ambs__v_block_at(x, x1);
        p = first + x;
        m = ambs__v_min_u8(ambs__v_load(p), ambs__v_load(p + span));
        for (o = AMBS__LANES; o < span; o += AMBS__LANES) m = ambs__v_min_u8(m, ambs__v_load(p + o));
        flags[b] = (unsigned char)(AMBS__ALONG_FLAT * ambs__v_allzero(ambs__v_subs_u8(full, m)));
        if (!dfirst) continue;
        d = dfirst + x;
        d0 = ambs__v_splat8(d[0]);
        dmin = ambs__v_min_u8(ambs__v_load(d), ambs__v_load(d + span));
        dmax = ambs__v_max_u8(ambs__v_load(d), ambs__v_load(d + span));
        for (o = AMBS__LANES; o < span; o += AMBS__LANES) {
            dmin = ambs__v_min_u8(dmin, ambs__v_load(d + o));
            dmax = ambs__v_max_u8(dmax, ambs__v_load(d + o));
        }
        flags[b] |= (unsigned char)(AMBS__ALONG_EDGE * !ambs__v_allzero(ambs__v_subs_u8(
                                                            ambs__v_max_u8(ambs__v_subs_u8(dmax, d0), ambs__v_subs_u8(d0, dmin)), lim)));
    }
}

#define ambs__v_blur_span_along_r AMBS__V(blur_span_along_r)
/* ambs__v_blur_span along a row (a block wide at least): the blocks'
   flags 64 at a time, then each block 255, over its kept taps, or
   plain. r: k->radius as a constant, for the kept block inline (the taps
   and their depths side by side, k->step = k->dstep = 1: along); 0, the
   kept block out of line */
static AMBS__INLINE AMBS__ATTR int ambs__v_blur_span_along_r(const ambs__blur_k *k, const unsigned char *first, int x,
                                                             int x1, unsigned char *out, const unsigned char *dfirst,
                                                             const int r)
{
    unsigned char flags[64];
    int block = 0;
    for (; x < x1; x += AMBS__LANES, ++block) {
        const unsigned char *p;
        x = ambs__v_block_at(x, x1);
        if ((block & 63) == 0) ambs__v_blur_flags_along(k, first, dfirst, x, x1, flags);
        p = first + x;
        if (flags[block & 63] & AMBS__ALONG_FLAT) /* before EDGE: a flat block's result is 255 */
            ambs__v_store(out + x, ambs__v_splat8(255));
        else if (dfirst && (flags[block & 63] & AMBS__ALONG_EDGE)) /* (a plain pass compiles no kept block) */
            ambs__v_store(out + x, r ? ambs__v_blur_block_kept_r(k, p, dfirst + x, r, 1)
                                     : ambs__v_blur_block_kept(k, p, dfirst + x));
        else
            ambs__v_store(out + x, k->madd ? ambs__v_blur_along(k, p) : ambs__v_blur_block(k, p));
    }
    return x;
}

#define ambs__v_blur_span_along AMBS__V(blur_span_along)
/* With AMBS__TABLE64 the kept block inline at AMBS__CONSTANT_RADII, as
   constants (the plain pass apart, without it); elsewhere, and at other
   radii, out of line */
static AMBS__ATTR int ambs__v_blur_span_along(const ambs__blur_k *k, const unsigned char *first, int x, int x1,
                                              unsigned char *out, const unsigned char *dfirst)
{
#if AMBS__TABLE64
    if (!dfirst) return ambs__v_blur_span_along_r(k, first, x, x1, out, NULL, 0);
#define AMBS__SPAN_AT(n) if (k->radius == n) return ambs__v_blur_span_along_r(k, first, x, x1, out, dfirst, n);
    AMBS__CONSTANT_RADII(AMBS__SPAN_AT)
#undef AMBS__SPAN_AT
#endif
    return ambs__v_blur_span_along_r(k, first, x, x1, out, dfirst, 0);
}

#define ambs__v_blur_span AMBS__V(blur_span)
static AMBS__ATTR int ambs__v_blur_span(const ambs__blur_k *k, const unsigned char *first, int x, int x1,
                                        unsigned char *out, const unsigned char *dfirst)
{
    /* k's fields the flat tests read, held here: out's byte stores may
       alias anything, so read through k they would be read again a block */
    ambs__blur_swept *const sw = k->swept;
    const int r = k->radius, y = sw ? sw->row : 0;
    int block = 0, t, next;
    if (x1 - x < AMBS__LANES) return x; /* no block: the caller's scalar pixels */
    if (k->step == 1) return ambs__v_blur_span_along(k, first, x, x1, out, dfirst);
    next = ambs__v_block_lead(k, first, x, x1); /* the sweep's blocks are these */
    if (sw) ambs__v_blur_sweep(k, first, dfirst, x, x1, next);
    for (; x < x1; x += next, next = AMBS__LANES, ++block) {
        const unsigned char *p;
        x = ambs__v_block_at(x, x1);
        p = first + x;
        if (sw && block < AMBS__SWEPT_BLOCKS) { /* row after row: the last shaded row */
            if (sw->shaded[block] < y - r) {
                ambs__v_store(out + x, ambs__v_splat8(255));
                continue;
            }
        } else { /* every tap 255 (unshaded): the result is 255 */
            ambs__v_V8 m = ambs__v_load(p);
            for (t = 1; t <= 2 * r; ++t) m = ambs__v_min_u8(m, ambs__v_load(p + k->at[t]));
            if (ambs__v_allzero(ambs__v_subs_u8(ambs__v_splat8(255), m))) {
                ambs__v_store(out + x, m);
                continue;
            }
        }
        ambs__v_store(out + x, dfirst && ambs__v_blur_crosses(k, dfirst, x, block) ? ambs__v_blur_block_kept(k, p, dfirst + x)
                                                                                    : ambs__v_blur_block(k, p));
    }
    return x;
}
#endif /* AMBS__T */
#ifndef AMBS__T

/* The best blur kernel this build and this CPU have, over [x, x1);
   returns where it stopped (x itself without one). */
static int ambs__blur_span(const ambs__blur_k *k, const unsigned char *first, int x, int x1, unsigned char *out,
                           const unsigned char *dfirst)
{
    const ambs__kernels *v = ambs__best_kernels();
    return v ? v->blur_span(k, first, x, x1, out, dfirst) : x;
}

/* Whether a row's n bytes are all 255: the kernel's test, else byte by
   byte. */
static int ambs__unshaded(const unsigned char *p, int n)
{
    const ambs__kernels *v = ambs__best_kernels();
    return v ? v->unshaded(p, n) : ambs__unshaded_bytes(p, n);
}

/* n values of a row from position from on, the row's first and last
   repeated where from..from + n - 1 reaches past its ends (what the
   reference's clamped taps read); the range overlaps the row */
static void ambs__clamped_copy(unsigned char *to, const unsigned char *row, int width, int from, int n)
{
    int before = from < 0 ? -from : 0, after = from + n > width ? from + n - width : 0;
    memset(to, row[0], (size_t)before);
    memcpy(to + before, row + from + before, (size_t)(n - before - after));
    memset(to + n - after, row[width - 1], (size_t)after);
}

/* A row of the horizontal pass through the kernel: its first and last
   AMBS__EDGE pixels from clamped copies of their taps (a stack buffer),
   the rest in place. Returns width, or 0 where the kernel took none (a
   row narrower than its block: the caller's scalar pixels). */
enum { AMBS__EDGE = 64, AMBS__EDGE_BUF = 3 * AMBS__EDGE + 2 * AMBS_MAX_BLUR_RADIUS };
static int ambs__blur_row_h(const ambs__blur_k *k, const unsigned char *row, const unsigned char *drow, int width,
                            unsigned char *out)
{
    unsigned char v[AMBS__EDGE_BUF], d[AMBS__EDGE_BUF];
    const int r = k->radius, e = AMBS__EDGE, n = e + 2 * r;
    if (width + 2 * r <= AMBS__EDGE_BUF) { /* narrow: the whole row from its copy */
        ambs__clamped_copy(v, row, width, -r, width + 2 * r);
        if (drow) ambs__clamped_copy(d, drow, width, -r, width + 2 * r);
        return ambs__blur_span(k, v, 0, width, out, drow ? d : NULL) >= width ? width : 0;
    }
    /* width > 320 - 2 r >= e + r: the edges' copies reach one end each, and
       the middle holds at least a block */
    ambs__clamped_copy(v, row, width, -r, n);
    if (drow) ambs__clamped_copy(d, drow, width, -r, n);
    ambs__blur_span(k, v, 0, e, out, drow ? d : NULL); /* e >= every target's block */
    ambs__blur_span(k, row + e - r, 0, width - 2 * e, out + e, drow ? drow + e - r : NULL);
    ambs__clamped_copy(v, row, width, width - e - r, n);
    if (drow) ambs__clamped_copy(d, drow, width, width - e - r, n);
    ambs__blur_span(k, v, 0, e, out + width - e, drow ? d : NULL);
    return width;
}

/* Row y of the vertical pass through the kernel: taps 0..2R are rows y -
   R .. y + R, clamped to the image where they reach past it (the kernel
   given those rows' offsets; the sweep is for the rows between).
   Returns width, or 0 (as above). */
static int ambs__blur_row_v(const ambs__blur_k *k, const unsigned char *src, size_t ss, const unsigned char *depth,
                            size_t ds, int width, int height, int y, unsigned char *out)
{
    const int r = k->radius;
    ambs__blur_k edge;
    int t, top;
    if (y >= r && y < height - r)
        return ambs__blur_span(k, src + (size_t)(y - r) * ss, 0, width, out, depth ? depth + (size_t)(y - r) * ds : NULL) >=
                       width
                   ? width
                   : 0;
    edge = *k;
    edge.swept = NULL;
    top = ambs__clamp(y - r, 0, height - 1);
    for (t = 0; t <= 2 * r; ++t) {
        int row = ambs__clamp(y - r + t, 0, height - 1) - top;
        edge.at[t] = (ptrdiff_t)row * (ptrdiff_t)ss;
        edge.dat[t] = (ptrdiff_t)row * (ptrdiff_t)ds;
    }
    ambs__blur_k_terms(&edge);
    return ambs__blur_span(&edge, src + (size_t)top * ss, 0, width, out, depth ? depth + (size_t)top * ds : NULL) >=
                   width
               ? width
               : 0;
}

/* ---- the fast blur ----------------------------------------------------------
   Taps are fixed offsets, and both blurs, plain and depth-aware, go
   through the SIMD layer's kernel (weights below 65536 multiply 16-bit
   values into 32-bit sums), the border pixels too: along a row from
   copies of the edges' taps with the end pixels repeated, down the
   columns with the clamped rows' offsets, which is what the reference's
   clamped taps read. The same integers as the reference, so the same
   bytes; only a row narrower than the kernel's block, or a build without
   one, takes the scalar pixel. */

/* One pixel whose taps all lie inside the line: v and d point at it. */
static int ambs__blur_tap_interior(const ambs_blur_plan *plan, const unsigned char *v,
                                   ptrdiff_t vstep, const unsigned char *d, ptrdiff_t dstep)
{
    int r = plan->radius, k, sum = 0, wsum = 0, centre = d ? d[0] : 0;
    for (k = -r; k <= r; ++k) {
        int q = plan->weight[k + r];
        if (d) {
            int dd = d[k * dstep] - centre;
            if (dd > plan->tolerance_levels || -dd > plan->tolerance_levels) continue;
            wsum += q;
        }
        sum += q * v[k * vstep];
    }
    return d ? (2 * sum + wsum) / (2 * wsum) : (sum + 32768) >> 16;
}

/* A plan whose centre weighs all of 65536 (sigma 0, or so small that the
   other taps round to 0) gives every pixel its own value, plain or
   depth-aware (the centre is always kept): a copy, exactly. */
static int ambs__blur_is_identity(const ambs_blur_plan *plan) { return plan->weight[plan->radius] == 65536; }

static void ambs__copy_rows(const unsigned char *src, size_t ss, unsigned char *dst, size_t ds, int width, int y0,
                            int y1)
{
    int y;
    if (ss == (size_t)width && ds == (size_t)width) { /* packed: one copy */
        memcpy(dst + (size_t)y0 * ds, src + (size_t)y0 * ss, (size_t)(y1 - y0) * (size_t)width);
        return;
    }
    for (y = y0; y < y1; ++y) memcpy(dst + (size_t)y * ds, src + (size_t)y * ss, (size_t)width);
}

/* The rows of a pass's source that may hold a value below 255, lo..hi;
   the others are known to be all 255 and are not tested again (the fused
   call tests a band's raw rows from each end up to the first shaded one:
   a row all 255 blurs to one all 255, so its blur passes and its
   composite know the rows above and below without reading them). */
typedef struct ambs__maybe_shaded { int lo, hi; } ambs__maybe_shaded;
static const ambs__maybe_shaded ambs__any_row = {0, AMBSHADOW_MAX_DIMENSION};

/* One separable pass over rows y0..y1-1, along x or along y; reference:
   every tap through ambs__blur_tap_line. */
static ambs_result ambs__blur_pass(const ambs_blur_plan *plan,
    const unsigned char *src, int width, int height, int src_stride,
    const unsigned char *depth, int depth_stride,
    unsigned char *dst, int dst_stride, int y0, int y1, int vertical, int reference, ambs__maybe_shaded maybe)
{
    ambs_blur_plan own;
    size_t ss, ds = 0, os;
    ambs__blur_k bk;
    ambs__blur_kept_tables kept;
    ambs__blur_swept swept;
    int x, y, r, simd, symmetric = 1, checked, shaded;
    ambs_result res;
    if (!plan) return AMBS_ERR_NULL_POINTER;
    own = *plan; /* the call's own copy: an output may hold the caller's struct */
    plan = &own;
    res = ambs__check_blur(plan, src, width, height, src_stride, depth, depth_stride, dst, dst_stride, y0, y1, &ss, &ds,
                           &os);
    if (res != AMBS_OK) return res;
    if (!reference && ambs__blur_is_identity(plan)) {
        ambs__copy_rows(src, ss, dst, os, width, y0, y1);
        return AMBS_OK;
    }
    r = plan->radius;
    /* while every weight fits 16 bits: the one plan left with a weight of
       65536 has it off the centre (a caller's plan that shifts the image by
       whole pixels, all other weights 0), which the kernel's 16-bit weights
       cannot hold and no plan_init makes; the scalar pixel takes it */
    simd = !reference;
    for (x = 0; x <= 2 * r; ++x) {
        simd &= plan->weight[x] < 65536;
        symmetric &= plan->weight[x] == plan->weight[2 * r - x];
    }
    simd &= r > 0 && ambs__best_kernels() != NULL; /* radius 0 is the identity: weight 65536 */
    ambs__blur_k_init(&bk, plan, symmetric, vertical ? (ptrdiff_t)ss : 1, vertical ? (ptrdiff_t)ds : 1, &kept);
    if (simd && vertical) {
        for (x = 0; x < AMBS__SWEPT_BLOCKS; ++x) swept.shaded[x] = swept.stepped[x] = -2; /* nothing read yet (rows are >= 0) */
        swept.upto = -2;
        bk.swept = &swept;
    }
    /* Rows whose taps are all 255 (45 % of the scene's) are set whole: the
       source rows up to checked are tested, shaded the last of them that
       is not all 255; a row skipped leaves the sweep's rows to be swept
       again after it (from the first row new to the window). */
    checked = (vertical ? ambs__clamp(y0 - r, 0, height - 1) : y0) - 1;
    shaded = -1;
    for (y = y0; y < y1; ++y) {
        const unsigned char *row = src + (size_t)y * ss;
        const unsigned char *drow = plan->depth_aware ? depth + (size_t)y * ds : NULL;
        unsigned char *out = dst + (size_t)y * os;
        if (!reference) { /* every tap of the row 255: every result 255, plain or depth-aware */
            const int top = vertical ? ambs__clamp(y - r, 0, height - 1) : y;
            const int bottom = vertical ? ambs__clamp(y + r, 0, height - 1) : y;
            for (; checked < bottom; ++checked) /* each source row tested once, if it may be shaded */
                if (checked + 1 >= maybe.lo && checked + 1 <= maybe.hi &&
                    !ambs__unshaded(src + (size_t)(checked + 1) * ss, width))
                    shaded = checked + 1;
            if (shaded < top) {
                memset(out, 255, (size_t)width);
                continue;
            }
        }
        /* [lo, hi): the pixels of this row whose taps need no clamping */
        int lo = vertical ? (y >= r && y < height - r ? 0 : width) : (r < width ? r : width);
        int hi = vertical ? width : (width - r > lo ? width - r : lo);
        if (reference) lo = hi = width;
        if (bk.swept) swept.row = y;
        x = !simd ? 0
            : vertical ? ambs__blur_row_v(&bk, src, ss, plan->depth_aware ? depth : NULL, ds, width, height, y, out)
                       : ambs__blur_row_h(&bk, row, drow, width, out);
        for (; x < width;) {
            int value;
            if (x >= lo && x < hi) {
                value = ambs__blur_tap_interior(plan, row + x, vertical ? (ptrdiff_t)ss : 1,
                                                drow ? drow + x : NULL, vertical ? (ptrdiff_t)ds : 1);
            } else if (vertical) {
                value = ambs__blur_tap_line(plan, src + x, (ptrdiff_t)ss, drow ? depth + x : NULL,
                                            (ptrdiff_t)ds, height, y);
            } else {
                value = ambs__blur_tap_line(plan, row, 1, drow, 1, width, x);
            }
            out[x++] = (unsigned char)value;
        }
    }
    return AMBS_OK;
}

/* One pass of the images' rows (vertical 0: along the rows, 1: down the columns). */
static ambs_result ambs__blur_pass_images(const ambs_blur_plan *plan, ambs_image src, ambs_image depth,
    ambs_image dst, int y0, int y1, int vertical)
{
    if (!ambs__image_fits(depth, src, 0) || !ambs__image_fits(dst, src, 0)) return AMBS_ERR_BAD_SIZE;
    return ambs__blur_pass(plan, (const unsigned char *)src.pixels, src.width, src.height, src.stride,
        (const unsigned char *)depth.pixels, depth.stride, (unsigned char *)dst.pixels, dst.stride, y0, y1,
        vertical, 0, ambs__any_row);
}

AMBSHADOW_DEF ambs_result ambs_blur_u8_h_rows(
    const ambs_blur_plan *plan, ambs_image src, ambs_image depth, ambs_image dst, int y0, int y1)
{
    return ambs__blur_pass_images(plan, src, depth, dst, y0, y1, 0);
}

AMBSHADOW_DEF ambs_result ambs_blur_u8_v_rows(
    const ambs_blur_plan *plan, ambs_image src, ambs_image depth, ambs_image dst, int y0, int y1)
{
    return ambs__blur_pass_images(plan, src, depth, dst, y0, y1, 1);
}

/* Both passes through tmp, fast or reference. */
static ambs_result ambs__blur_both(const ambs_blur_plan *plan,
    const unsigned char *src, int width, int height, int src_stride,
    const unsigned char *depth, int depth_stride,
    unsigned char *tmp, int tmp_stride,
    unsigned char *dst, int dst_stride, int reference)
{
    ambs_blur_plan own;
    size_t ss, ds = 0, ts, os;
    ambs_result r;
    if (!plan) return AMBS_ERR_NULL_POINTER;
    own = *plan; /* the call's own copy: an output may hold the caller's struct */
    plan = &own;
    r = ambs__check_blur(plan, src, width, height, src_stride, depth, depth_stride, dst, dst_stride, 0, height, &ss, &ds,
                         &os);
    if (r != AMBS_OK) return r;
    if ((r = ambs__check_image(tmp, width, height, tmp_stride, 1, 1, &ts)) != AMBS_OK) return r;
    if (ambs__overlap(tmp, ts, 1, src, ss, 1, width, height) ||
        ambs__overlap(tmp, ts, 1, dst, os, 1, width, height) ||
        (plan->depth_aware && ambs__overlap(tmp, ts, 1, depth, ds, 1, width, height)))
        return AMBS_ERR_OVERLAP;
    if (!reference && ambs__blur_is_identity(plan)) { /* one copy, tmp unused */
        ambs__copy_rows(src, ss, dst, os, width, 0, height);
        return AMBS_OK;
    }
    r = ambs__blur_pass(plan, src, width, height, src_stride, depth, depth_stride, tmp,
                        tmp_stride, 0, height, 0, reference, ambs__any_row);
    AMBSHADOW_ASSERT(r == AMBS_OK);
    return ambs__blur_pass(plan, tmp, width, height, tmp_stride, depth, depth_stride, dst,
                           dst_stride, 0, height, 1, reference, ambs__any_row);
}

/* Both passes of the images, fast (reference 0) or the reference (1). */
static ambs_result ambs__blur_images(const ambs_blur_plan *plan, ambs_image src, ambs_image depth, ambs_image tmp,
    ambs_image dst, int reference)
{
    if (!ambs__image_fits(depth, src, 0) || !ambs__image_fits(tmp, src, 0) || !ambs__image_fits(dst, src, 0))
        return AMBS_ERR_BAD_SIZE;
    return ambs__blur_both(plan, (const unsigned char *)src.pixels, src.width, src.height, src.stride,
        (const unsigned char *)depth.pixels, depth.stride, (unsigned char *)tmp.pixels, tmp.stride,
        (unsigned char *)dst.pixels, dst.stride, reference);
}

AMBSHADOW_DEF ambs_result ambs_blur_u8(
    const ambs_blur_plan *plan, ambs_image src, ambs_image depth, ambs_image tmp, ambs_image dst)
{
    return ambs__blur_images(plan, src, depth, tmp, dst, 0);
}

AMBSHADOW_DEF ambs_result ambs_blur_u8_reference(
    const ambs_blur_plan *plan, ambs_image src, ambs_image depth, ambs_image tmp, ambs_image dst)
{
    return ambs__blur_images(plan, src, depth, tmp, dst, 1);
}

static ambs_result ambs__blur_f32(const ambs_blur_plan *plan,
    const float *src, int width, int height, int src_stride,
    const unsigned char *depth, int depth_stride,
    float *tmp, int tmp_stride, float *dst, int dst_stride)
{
    const int fs = (int)sizeof(float);
    ambs_blur_plan own;
    size_t ss, dps = 0, ts, os;
    ambs_result r;
    int pass, x, y, k;
    if (!plan) return AMBS_ERR_NULL_POINTER;
    own = *plan; /* the call's own copy: an output may hold the caller's struct */
    plan = &own;
    if ((r = ambs__check_blur_plan(plan)) != AMBS_OK) return r;
    if ((r = ambs__check_image(src, width, height, src_stride, fs, fs, &ss)) != AMBS_OK ||
        (plan->depth_aware &&
         (r = ambs__check_image(depth, width, height, depth_stride, 1, 1, &dps)) != AMBS_OK) ||
        (r = ambs__check_image(tmp, width, height, tmp_stride, fs, fs, &ts)) != AMBS_OK ||
        (r = ambs__check_image(dst, width, height, dst_stride, fs, fs, &os)) != AMBS_OK)
        return r;
    if (ambs__overlap(src, ss, fs, tmp, ts, fs, width, height) ||
        ambs__overlap(src, ss, fs, dst, os, fs, width, height) ||
        ambs__overlap(tmp, ts, fs, dst, os, fs, width, height) ||
        (plan->depth_aware && (ambs__overlap(depth, dps, 1, tmp, ts, fs, width, height) ||
                               ambs__overlap(depth, dps, 1, dst, os, fs, width, height))))
        return AMBS_ERR_OVERLAP;
    for (pass = 0; pass < 2; ++pass) { /* horizontal src -> tmp, vertical tmp -> dst */
        const unsigned char *in = pass ? (const unsigned char *)tmp : (const unsigned char *)src;
        unsigned char *to = pass ? (unsigned char *)dst : (unsigned char *)tmp;
        size_t is = pass ? ts : ss, ds = pass ? os : ts;
        for (y = 0; y < height; ++y)
            for (x = 0; x < width; ++x) {
                const int own_depth = plan->depth_aware ? depth[(size_t)y * dps + (size_t)x] : 0;
                double sum = 0.0, kept = 0.0;
                for (k = -plan->radius; k <= plan->radius; ++k) {
                    int tx = pass ? x : ambs__clamp(x + k, 0, width - 1);
                    int ty = pass ? ambs__clamp(y + k, 0, height - 1) : y;
                    const int dd = plan->depth_aware ? depth[(size_t)ty * dps + (size_t)tx] - own_depth : 0;
                    if (dd > plan->tolerance_levels || -dd > plan->tolerance_levels) continue; /* across an edge */
                    sum += plan->weight[k + plan->radius] * (double)*ambs__f32_at((const float *)(const void *)in, is, tx, ty);
                    kept += plan->weight[k + plan->radius];
                }
                /* kept: 65536 for a plain plan; above 0 for a depth-aware one (its centre, always kept) */
                ((float *)(void *)(to + (size_t)y * ds))[x] = (float)(sum / kept);
            }
    }
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_blur_f32(
    const ambs_blur_plan *plan, ambs_image src, ambs_image depth, ambs_image tmp, ambs_image dst)
{
    if (!ambs__image_fits(depth, src, 0) || !ambs__image_fits(tmp, src, 0) || !ambs__image_fits(dst, src, 0))
        return AMBS_ERR_BAD_SIZE;
    return ambs__blur_f32(plan, (const float *)src.pixels, src.width, src.height, src.stride,
        (const unsigned char *)depth.pixels, depth.stride, (float *)tmp.pixels, tmp.stride, (float *)dst.pixels,
        dst.stride);
}

/* ==========================================================================
   [6] COMPOSITE: the ambient over the colour
   Inside: the parameters and their checks, the kernel
   (ambs__v_composite_span, once per target), the driver
   (ambs__composite_rows: ambs_composite, ambs_composite_rows) whose scalar
   pixel alone is the reference (ambs_composite_reference, _reference_rows).
   GLSL: AMBS_GL_FS_COMPOSITE; GL driver: ambs__gl_composite_pass (block [10]).
   Tests: tests/cpu/composite.c; GL == CPU: tests/test_gl.c (test_caller_frame).
   ========================================================================== */

AMBSHADOW_DEF ambs_composite_params ambs_composite_default(void)
{
    ambs_composite_params p;
    p.strength = 1.0f;
    p.tint[0] = p.tint[1] = p.tint[2] = 0;
    p.blend = AMBS_BLEND_REPLACE;
    return p;
}

/* The composite's parameter checks and its 8-bit strength, shared by the
   CPU and GL paths. */
static ambs_result ambs__check_composite(const ambs_composite_params *params)
{
    if (!params) return AMBS_ERR_NULL_POINTER;
    if (!ambs__finite(params->strength)) return AMBS_ERR_NOT_FINITE;
    if (params->blend != AMBS_BLEND_REPLACE && params->blend != AMBS_BLEND_OVER) return AMBS_ERR_BAD_ARGUMENT;
    return params->strength <= 0.0f || params->strength > 1.0f ? AMBS_ERR_BAD_STRENGTH : AMBS_OK;
}

static int ambs__strength_q(const ambs_composite_params *params)
{
    return (int)floor((double)params->strength * 255.0 + 0.5);
}

/* The composite in 16-bit lanes, four channels a pixel: each ambient byte
   spread over its pixel's RGBA, then section 8's ae and f per lane (tint
   in the channel lanes, f = 255 in the alpha lane, so div255(alpha * 255)
   keeps alpha), out = div255(c * f); AMBS_BLEND_OVER adds div255(d * (255
   - alpha)) of what out holds in every lane (alpha included: section 8's
   a + div255(d_a (255 - a))), saturated at 255. div255(x) is
   (x + 128 + ((x + 128) >> 8)) >> 8, exact for x <= 255 * 255. */
typedef struct ambs__comp_k {
    int strength_q, plain; /* plain: strength 1 and black tint, so f = a */
    int over;              /* AMBS_BLEND_OVER: + div255(out * (255 - alpha)) */
    unsigned short tint[32], alpha[32]; /* per lane: (t0, t1, t2, 0), (0, 0, 0, 255) */
} ambs__comp_k;

#endif /* !AMBS__T */
#ifdef AMBS__T /* ---- the composite kernel, once per target ---- */
#define ambs__v_div255 AMBS__V(div255)
static AMBS__ATTR ambs__v_V16 ambs__v_div255(ambs__v_V16 x)
{
    x = ambs__v_add16(x, ambs__v_splat16(128));
    return ambs__v_shr16(ambs__v_add16(x, ambs__v_shr16(x, 8)), 8);
}

#define ambs__v_shade AMBS__V(shade)
static AMBS__INLINE AMBS__ATTR ambs__v_V16 ambs__v_shade(const ambs__comp_k *k, ambs__v_V16 c, ambs__v_V16 a)
{
    const ambs__v_V16 full = ambs__v_splat16(255);
    ambs__v_V16 f = a; /* strength 1, tint black: f = a */
    if (!k->plain) {
        ambs__v_V16 ae = ambs__v_sub16(
            full, ambs__v_div255(ambs__v_mul16(ambs__v_sub16(full, a), ambs__v_splat16(k->strength_q))));
        f = ambs__v_add16(ae, ambs__v_div255(ambs__v_mul16(ambs__v_sub16(full, ae), ambs__v_load16(k->tint))));
    }
    f = ambs__v_or16(f, ambs__v_load16(k->alpha));
    return ambs__v_div255(ambs__v_mul16(c, f));
}

#define ambs__v_under AMBS__V(under)
/* div255(d * (255 - the pixel's alpha)) per lane */
static AMBS__ATTR ambs__v_V16 ambs__v_under(ambs__v_V16 d, ambs__v_V16 c)
{
    return ambs__v_div255(ambs__v_mul16(d, ambs__v_sub16(ambs__v_splat16(255), ambs__v_alpha16(c))));
}

#define ambs__v_composite_span AMBS__V(composite_span)
static AMBS__ATTR int ambs__v_composite_span(const ambs__comp_k *k, const unsigned char *rgba,
                                             const unsigned char *amb, int x, int x1, unsigned char *out)
{
    /* An unshaded block (every a 255): f = 255, out = c exactly; in
       place, nothing to write. Into an out of its own, AVX-512 shades
       every block untested: the branch on the test mispredicted where
       shade began and ended, 13 % of the pass and 5 % of ambs_shade at
       1080p. AVX2 (8 pixels a block) measured 2 % slower so, and keeps
       the test, as the narrower targets do (not measured). */
    const int test_unshaded = !k->over && (out == rgba || AMBS__LANES < 64);
    for (; x + AMBS__LANES / 4 <= x1; x += AMBS__LANES / 4) {
        ambs__v_V8 c = ambs__v_load(rgba + 4 * x), a = ambs__v_spread(amb + x);
        if (test_unshaded && ambs__v_allzero(ambs__v_subs_u8(ambs__v_splat8(255), a))) {
            if (out != rgba) ambs__v_store(out + 4 * x, c);
            continue;
        }
        ambs__v_V16 lo = ambs__v_shade(k, ambs__v_lo16(c), ambs__v_lo16(a));
        ambs__v_V16 hi = ambs__v_shade(k, ambs__v_hi16(c), ambs__v_hi16(a));
        if (k->over) { /* what out holds, behind; pack16 saturates the sum at 255 */
            ambs__v_V8 d = ambs__v_load(out + 4 * x);
            lo = ambs__v_add16(lo, ambs__v_under(ambs__v_lo16(d), ambs__v_lo16(c)));
            hi = ambs__v_add16(hi, ambs__v_under(ambs__v_hi16(d), ambs__v_hi16(c)));
        }
        ambs__v_store(out + 4 * x, ambs__v_pack16(lo, hi));
    }
    return x;
}
#endif /* AMBS__T */
#ifndef AMBS__T



/* The best composite kernel this build and this CPU have, over [x, x1);
   returns where it stopped (x itself without one). */
static int ambs__composite_span(const ambs__comp_k *k, const unsigned char *rgba, const unsigned char *amb,
                                int x, int x1, unsigned char *out)
{
    const ambs__kernels *v = ambs__best_kernels();
    return v ? v->composite_span(k, rgba, amb, x, x1, out) : x;
}

/* The composite's driver: the kernel over each row, then the scalar
   pixel for the rest; reference 1: the scalar pixel alone, every pixel
   (ambs_composite_reference). */
static ambs_result ambs__composite_rows(const ambs_composite_params *params,
    const unsigned char *rgba, int width, int height, int rgba_stride,
    const unsigned char *ambient, int ambient_stride,
    unsigned char *out, int out_stride, int y0, int y1, int reference, ambs__maybe_shaded maybe)
{
    ambs_composite_params own;
    size_t cs, as, os;
    ambs_result r;
    int x, y, c, strength_q, factor[3][256], factors = 0;
    ambs__comp_k ck;
    if (!params) return AMBS_ERR_NULL_POINTER;
    own = *params; /* the call's own copy: an output may hold the caller's struct */
    params = &own;
    if ((r = ambs__check_composite(params)) != AMBS_OK) return r;
    if ((r = ambs__check_image(rgba, width, height, rgba_stride, 4, 1, &cs)) != AMBS_OK) return r;
    if ((r = ambs__check_image(ambient, width, height, ambient_stride, 1, 1, &as)) != AMBS_OK) return r;
    if ((r = ambs__check_image(out, width, height, out_stride, 4, 1, &os)) != AMBS_OK) return r;
    if ((r = ambs__check_rows(height, y0, y1)) != AMBS_OK) return r;
    /* Writing over the colour input is fine pixel by pixel, but only when the
       two are the same buffer; any other overlap would read written bytes. */
    if ((out != rgba || os != cs) && ambs__overlap(rgba, cs, 4, out, os, 4, width, height))
        return AMBS_ERR_OVERLAP;
    if (ambs__overlap(ambient, as, 1, out, os, 4, width, height)) return AMBS_ERR_OVERLAP;
    strength_q = ambs__strength_q(params);
    ck.strength_q = strength_q;
    ck.plain = strength_q == 255 && !params->tint[0] && !params->tint[1] && !params->tint[2];
    ck.over = params->blend == AMBS_BLEND_OVER;
    for (x = 0; x < 32; ++x) { /* the widest target's 16-bit lanes */
        ck.tint[x] = x % 4 == 3 ? 0 : params->tint[x % 4];
        ck.alpha[x] = x % 4 == 3 ? 255 : 0;
    }
    for (y = y0; y < y1; ++y) {
        const unsigned char *src = rgba + (size_t)y * cs;
        const unsigned char *amb = ambient + (size_t)y * as;
        unsigned char *dst = out + (size_t)y * os;
        if (!reference && !ck.over && (y < maybe.lo || y > maybe.hi || ambs__unshaded(amb, width))) {
            /* f = 255 everywhere: out = colour */
            if (dst != src) memcpy(dst, src, 4 * (size_t)width);
            continue;
        }
        const int x0 = reference ? 0 : ambs__composite_span(&ck, src, amb, 0, width, dst);
        if (x0 < width && !factors) { /* the scalar pixels' f: it depends on the ambient byte and the
                                         channel only, 3 x 256 values (made once a call, and only
                                         where the kernel leaves pixels: the fused call's bands) */
            for (x = 0; x < 256; ++x) {
                int ae = 255 - ambs__div255((255 - x) * strength_q);
                for (c = 0; c < 3; ++c) factor[c][x] = ae + ambs__div255((255 - ae) * params->tint[c]);
            }
            factors = 1;
        }
        if (ck.over)
            for (x = x0; x < width; ++x) {
                int a = src[4 * x + 3];
                for (c = 0; c < 3; ++c) {
                    int v = ambs__div255(src[4 * x + c] * factor[c][amb[x]]) + ambs__div255(dst[4 * x + c] * (255 - a));
                    dst[4 * x + c] = (unsigned char)(v > 255 ? 255 : v);
                }
                dst[4 * x + 3] = (unsigned char)(a + ambs__div255(dst[4 * x + 3] * (255 - a)));
            }
        else
            for (x = x0; x < width; ++x) {
                for (c = 0; c < 3; ++c)
                    dst[4 * x + c] = (unsigned char)ambs__div255(src[4 * x + c] * factor[c][amb[x]]);
                dst[4 * x + 3] = src[4 * x + 3];
            }
    }
    return AMBS_OK;
}

/* The composite's rows, by the kernel (reference 0) or by the scalar
   expressions alone (1). */
static ambs_result ambs__composite_images(const ambs_composite_params *params, ambs_image rgba,
    ambs_image ambient, ambs_image out, int y0, int y1, int reference)
{
    if (!ambs__image_fits(ambient, rgba, 0) || !ambs__image_fits(out, rgba, 0)) return AMBS_ERR_BAD_SIZE;
    return ambs__composite_rows(params, (const unsigned char *)rgba.pixels, rgba.width, rgba.height,
        rgba.stride, (const unsigned char *)ambient.pixels, ambient.stride, (unsigned char *)out.pixels,
        out.stride, y0, y1, reference, ambs__any_row);
}

AMBSHADOW_DEF ambs_result ambs_composite_rows(
    const ambs_composite_params *params, ambs_image rgba, ambs_image ambient, ambs_image out, int y0, int y1)
{
    return ambs__composite_images(params, rgba, ambient, out, y0, y1, 0);
}

AMBSHADOW_DEF ambs_result ambs_composite_reference_rows(
    const ambs_composite_params *params, ambs_image rgba, ambs_image ambient, ambs_image out, int y0, int y1)
{
    return ambs__composite_images(params, rgba, ambient, out, y0, y1, 1);
}

AMBSHADOW_DEF ambs_result ambs_composite(
    const ambs_composite_params *params, ambs_image rgba, ambs_image ambient, ambs_image out)
{
    return ambs_composite_rows(params, rgba, ambient, out, 0, rgba.height);
}

AMBSHADOW_DEF ambs_result ambs_composite_reference(const ambs_composite_params *params, ambs_image rgba,
    ambs_image ambient, ambs_image out)
{
    return ambs_composite_reference_rows(params, rgba, ambient, out, 0, rgba.height);
}

/* ==========================================================================
   [7] THE FUSED CALL: ambs_shade, the whole pipeline in bands
   Inside: the scratch size, ambs_shade_rows (ambient, blur and composite
   band by band through the passes' drivers above), ambs_shade.
   GL: ambs_gl_run_passes (block [10]).
   Tests: tests/cpu/shade.c (== the passes one by one).
   ========================================================================== */

static int ambs__band_rows(int band_rows) { return band_rows ? band_rows : 64; }

/* given, or the default plan made in *store: what a NULL plan means. */
static const ambs_ambient_plan *ambs__ambient_or_default(const ambs_ambient_plan *given, ambs_ambient_plan *store)
{
    ambs_ambient_params ap = ambs_ambient_default();
    if (given) return given;
    ambs_ambient_plan_init(store, &ap);
    return store;
}

static const ambs_blur_plan *ambs__blur_or_default(const ambs_blur_plan *given, ambs_blur_plan *store)
{
    ambs_blur_params bp = ambs_blur_default();
    if (given) return given;
    ambs_blur_plan_init(store, &bp);
    return store;
}

/* What the scratch holds: three band buffers of (band + 2 radius) rows
   (raw, horizontal blur, vertical blur), then the ambient's sweep, kept
   there rather than on the stack (its 30 KB doubled the call's stack,
   and a job system's threads may have little), at a multiple of its
   alignment: pad bytes at most. 0 on a bad argument. */
typedef struct ambs__sweep_align { char c; ambs__amb_sweep sweep; } ambs__sweep_align;
enum { AMBS__SWEEP_PAD = (int)offsetof(ambs__sweep_align, sweep) - 1 };
static size_t ambs__shade_scratch(int width, int radius, int band_rows)
{
    size_t rows;
    if (width <= 0 || width > AMBSHADOW_MAX_DIMENSION || band_rows < 0 || band_rows > AMBSHADOW_MAX_DIMENSION)
        return 0;
    rows = (size_t)ambs__band_rows(band_rows) + 2 * (size_t)radius;
    return 3 * rows * (size_t)width + AMBS__SWEEP_PAD + sizeof(ambs__amb_sweep);
}

/* The blur's reach in a band's halo: none for the identity (a copy). */
static int ambs__shade_radius(const ambs_blur_plan *blur) { return ambs__blur_is_identity(blur) ? 0 : blur->radius; }

AMBSHADOW_DEF size_t ambs_shade_scratch_size(const ambs_blur_plan *blur, int width, int band_rows)
{
    ambs_blur_plan def;
    blur = ambs__blur_or_default(blur, &def);
    if (ambs__check_blur_plan(blur) != AMBS_OK) return 0;
    return ambs__shade_scratch(width, ambs__shade_radius(blur), band_rows);
}

AMBSHADOW_DEF ambs_result ambs_shade_rows(const ambs_shade_desc *desc, int y0, int y1)
{
    ambs_ambient_plan def_ambient;
    ambs_blur_plan def_blur;
    ambs_composite_params cp;
    ambs_shade_desc own;
    const ambs_shade_desc *d;
    const ambs_ambient_plan *plan;
    const ambs_blur_plan *blur;
    ambs__amb_sweep *sweep;
    size_t ds, cs, os, need, rows;
    uintptr_t sweep_at;
    unsigned char *raw, *tmp, *blurred, *shaded;
    ambs__maybe_shaded last = {0, -1}, in_window, in_band; /* last: absolute rows, none yet */
    ambs_result r;
    int w, h, band, radius, b0, done, prev_s0 = 0, v0, v1;
    if (!desc) return AMBS_ERR_NULL_POINTER;
    own = *desc; /* the call's own copy: an output may hold the caller's struct */
    d = &own;
    w = d->width;
    h = d->height;
    plan = ambs__ambient_or_default(d->ambient, &def_ambient);
    blur = ambs__blur_or_default(d->blur, &def_blur);
    if (plan != &def_ambient) def_ambient = *plan, plan = &def_ambient; /* copies, as above */
    if (blur != &def_blur) def_blur = *blur, blur = &def_blur;
    cp = d->composite ? *d->composite : ambs_composite_default();
    if ((r = ambs__check_plan(plan)) != AMBS_OK || (r = ambs__check_blur_plan(blur)) != AMBS_OK ||
        (r = ambs__check_composite(&cp)) != AMBS_OK)
        return r;
    if (plan->half_resolution) return AMBS_ERR_HALF_RESOLUTION; /* its offsets are for the half-size map */
    if ((r = ambs__check_image(d->depth, w, h, d->depth_stride, 1, 1, &ds)) != AMBS_OK ||
        (r = ambs__check_image(d->colour, w, h, d->colour_stride, 4, 1, &cs)) != AMBS_OK ||
        (r = ambs__check_image(d->out, w, h, d->out_stride, 4, 1, &os)) != AMBS_OK ||
        (r = ambs__check_rows(h, y0, y1)) != AMBS_OK)
        return r;
    if (d->band_rows < 0 || d->band_rows > AMBSHADOW_MAX_DIMENSION) return AMBS_ERR_BAD_ARGUMENT;
    radius = ambs__shade_radius(blur);
    need = ambs__shade_scratch(w, radius, d->band_rows);
    if (!d->scratch || d->scratch_size < need) return AMBS_ERR_SCRATCH_TOO_SMALL;
    if (ambs__overlap(d->depth, ds, 1, d->out, os, 4, w, h) ||
        ((d->out != d->colour || os != cs) && ambs__overlap(d->colour, cs, 4, d->out, os, 4, w, h)) ||
        ambs__overlaps_image(d->scratch, need, d->depth, ds, 1, w, h) ||
        ambs__overlaps_image(d->scratch, need, d->colour, cs, 4, w, h) ||
        ambs__overlaps_image(d->scratch, need, d->out, os, 4, w, h))
        return AMBS_ERR_OVERLAP;
    band = ambs__band_rows(d->band_rows);
    rows = (size_t)band + 2 * (size_t)radius;
    raw = (unsigned char *)d->scratch;
    tmp = raw + rows * (size_t)w;
    blurred = tmp + rows * (size_t)w;
    sweep_at = (uintptr_t)(blurred + rows * (size_t)w) % (uintptr_t)(AMBS__SWEEP_PAD + 1);
    sweep = (ambs__amb_sweep *)(void *)(blurred + rows * (size_t)w + (sweep_at ? AMBS__SWEEP_PAD + 1 - sweep_at : 0));
    ambs__amb_sweep_init(sweep, plan, d->depth, w, h, ds); /* one sweep down the bands: each row's runs go on */
    for (b0 = y0, done = -1; b0 < y1; b0 += band) {
        /* the band, and the halo rows its vertical blur reads (clamped taps
           only ever reach past the halo at the image's own edges); the rows
           of the last band's halo that this one reads again are moved up,
           blurred across already, so each row is shaded and blurred once */
        int b1 = y1 - b0 < band ? y1 : b0 + band;
        int s0 = b0 - radius < 0 ? 0 : b0 - radius, s1 = b1 + radius > h ? h : b1 + radius, n = s1 - s0, k = 0;
        const unsigned char *dband = d->depth + (size_t)s0 * ds;
        if (done > s0) {
            k = done - s0;
            memmove(tmp, tmp + (size_t)(s0 - prev_s0) * (size_t)w, (size_t)k * (size_t)w);
        }
        ambs__amb_sweep_rows(sweep, s0 + k, s1, raw + (size_t)k * (size_t)w, (size_t)w);
        { /* the window's rows that may be shaded: the new raw rows tested
             once, from each end (a frame's sky and ground are rows all 255),
             the carried ones as the last band found them */
            int top = s0 + k, bottom = s1 - 1;
            const int clo = last.lo > s0 ? last.lo : s0, chi = last.hi < s0 + k - 1 ? last.hi : s0 + k - 1;
            while (top <= bottom && ambs__unshaded(raw + (size_t)(top - s0) * (size_t)w, w)) ++top;
            while (bottom > top && ambs__unshaded(raw + (size_t)(bottom - s0) * (size_t)w, w)) --bottom;
            last.lo = clo <= chi ? clo : top; /* none: lo > hi */
            last.hi = top <= bottom ? bottom : chi;
        }
        in_window.lo = last.lo - s0, in_window.hi = last.hi - s0;
        /* the band's rows [v0, v1) whose taps may reach a shaded row (in the
           window's rows): the rest blur to 255, not blurred at all, and the
           composite copies their colour */
        v0 = v1 = b0 - s0; /* none */
        if (cp.blend == AMBS_BLEND_OVER) { /* whose composite reads every row's blur */
            v1 = b1 - s0;
        } else if (in_window.lo <= in_window.hi) {
            v0 = ambs__clamp(in_window.lo - radius, b0 - s0, b1 - s0);
            v1 = ambs__clamp(in_window.hi + radius + 1, v0, b1 - s0);
        }
        in_band.lo = v0 - (b0 - s0), in_band.hi = v1 - 1 - (b0 - s0);
        if (radius == 0) { /* the blur is a copy: composite the raw rows */
            r = AMBS_OK;
            shaded = raw;
        } else {
            r = ambs__blur_pass(blur, raw, w, n, w, dband, (int)ds, tmp, w, k, n, 0, 0, in_window);
            if (r == AMBS_OK) r = ambs__blur_pass(blur, tmp, w, n, w, dband, (int)ds, blurred, w, v0, v1, 1, 0, in_window);
            shaded = blurred;
        }
        prev_s0 = s0;
        done = s1;
        if (r == AMBS_OK)
            r = ambs__composite_rows(&cp, d->colour + (size_t)b0 * cs, w, b1 - b0, (int)cs,
                                    shaded + (size_t)(b0 - s0) * (size_t)w, w, d->out + (size_t)b0 * os, (int)os,
                                    0, b1 - b0, 0, in_band);
        AMBSHADOW_ASSERT(r == AMBS_OK); /* everything was checked above */
        (void)r;
    }
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_shade(const ambs_shade_desc *desc)
{
    return ambs_shade_rows(desc, 0, desc ? desc->height : 0);
}

/* ==========================================================================
   [8] HALF RESOLUTION: down- and upsampling
   Inside: ambs_downsample_u8, ambs_upsample_u8_rows, ambs_upsample_u8.
   GLSL: AMBS_GL_FS_UPSAMPLE; GL driver: ambs__gl_ambient_pass (block [10]).
   Tests: tests/cpu/levels.c; GL == CPU: tests/test_gl.c.
   ========================================================================== */

static ambs_result ambs__downsample_u8(const unsigned char *depth, int width, int height,
    int depth_stride, unsigned char *half, int half_stride)
{
    size_t ds, hs;
    ambs_result r;
    int hw = AMBS_HALF_SIZE(width), hh = AMBS_HALF_SIZE(height), x, y;
    if ((r = ambs__check_image(depth, width, height, depth_stride, 1, 1, &ds)) != AMBS_OK ||
        (r = ambs__check_image(half, hw, hh, half_stride, 1, 1, &hs)) != AMBS_OK)
        return r;
    if (ambs__overlap_rows(half, hs, (size_t)hw, hh, depth, ds, (size_t)width, height)) return AMBS_ERR_OVERLAP;
    for (y = 0; y < hh; ++y)
        for (x = 0; x < hw; ++x) half[(size_t)y * hs + (size_t)x] = depth[(size_t)(2 * y) * ds + (size_t)(2 * x)];
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_downsample_u8(ambs_image depth, ambs_image half)
{
    if (!ambs__image_fits(half, depth, 1))
        return AMBS_ERR_BAD_SIZE;
    return ambs__downsample_u8((const unsigned char *)depth.pixels, depth.width, depth.height, depth.stride,
        (unsigned char *)half.pixels, half.stride);
}

static ambs_result ambs__upsample_u8_rows(const unsigned char *half_ambient, int half_stride,
    const unsigned char *depth, int width, int height, int depth_stride,
    unsigned char *out, int out_stride, int y0, int y1)
{
    size_t hs, ds, os;
    ambs_result r;
    int hw = AMBS_HALF_SIZE(width), hh = AMBS_HALF_SIZE(height), x, y, c;
    if ((r = ambs__check_image(half_ambient, hw, hh, half_stride, 1, 1, &hs)) != AMBS_OK ||
        (r = ambs__check_image(depth, width, height, depth_stride, 1, 1, &ds)) != AMBS_OK ||
        (r = ambs__check_image(out, width, height, out_stride, 1, 1, &os)) != AMBS_OK ||
        (r = ambs__check_rows(height, y0, y1)) != AMBS_OK)
        return r;
    if (ambs__overlap(depth, ds, 1, out, os, 1, width, height) ||
        ambs__overlap_rows(half_ambient, hs, (size_t)hw, hh, out, os, (size_t)width, height))
        return AMBS_ERR_OVERLAP;
    for (y = y0; y < y1; ++y) {
        /* the co-located half row first, then the nearer neighbour */
        const unsigned char *drow = depth + (size_t)y * ds, *crow[2], *arow[2];
        unsigned char *orow = out + (size_t)y * os;
        int cy0 = y >> 1, cy1 = ambs__clamp(y & 1 ? cy0 + 1 : cy0 - 1, 0, hh - 1);
        crow[0] = depth + (size_t)(2 * cy0) * ds;
        crow[1] = depth + (size_t)(2 * cy1) * ds;
        arow[0] = half_ambient + (size_t)cy0 * hs;
        arow[1] = half_ambient + (size_t)cy1 * hs;
        for (x = 0; x < width; ++x) {
            int cx[2], d = drow[x], best = 0, best_diff = 256;
            cx[0] = x >> 1;
            cx[1] = ambs__clamp(x & 1 ? cx[0] + 1 : cx[0] - 1, 0, hw - 1);
            for (c = 0; c < 4 && best_diff; ++c) { /* (0,0), (1,0), (0,1), (1,1); the first nearest wins */
                int diff = crow[c >> 1][2 * cx[c & 1]] - d;
                if (diff < 0) diff = -diff;
                if (diff < best_diff) {
                    best_diff = diff;
                    best = c;
                }
            }
            orow[x] = arow[best >> 1][cx[best & 1]];
        }
    }
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_upsample_u8_rows(
    ambs_image half_ambient, ambs_image depth, ambs_image out, int y0, int y1)
{
    if (!ambs__image_fits(half_ambient, depth, 1) || !ambs__image_fits(out, depth, 0))
        return AMBS_ERR_BAD_SIZE;
    return ambs__upsample_u8_rows((const unsigned char *)half_ambient.pixels, half_ambient.stride,
        (const unsigned char *)depth.pixels, depth.width, depth.height, depth.stride,
        (unsigned char *)out.pixels, out.stride, y0, y1);
}

AMBSHADOW_DEF ambs_result ambs_upsample_u8(ambs_image half_ambient, ambs_image depth, ambs_image out)
{
    return ambs_upsample_u8_rows(half_ambient, depth, out, 0, depth.height);
}

/* ==========================================================================
   [9] QUALITY LEVELS, THE CONVERGED REFERENCE, THE ERROR
   Inside: the levels' table (AMBS_QUALITIES), ambs_quality_apply, the
   converged reference (ambs_ambient_converged), ambs_measure_error.
   Tests: tests/cpu/levels.c, layers.c; GL at every level: tests/test_gl.c.
   ========================================================================== */

typedef struct ambs__quality_row {
    const char *name, *what;
    int taps, set, interleave, half;
    ambs_blur_shape shape;
    int depth_aware;
} ambs__quality_row;
#define AMBS__QUALITY_ROW(NAME, name, taps, set, il, half, shape, aware, what) {name, what, taps, set, il, half, shape, aware},
static const ambs__quality_row ambs__qualities[AMBS_QUALITY_COUNT] = {AMBS_QUALITIES(AMBS__QUALITY_ROW)};
#undef AMBS__QUALITY_ROW

AMBSHADOW_DEF ambs_result ambs_quality_apply(ambs_quality q, ambs_ambient_params *ambient, ambs_blur_params *blur)
{
    const ambs__quality_row *row;
    if ((int)q < 0 || q >= AMBS_QUALITY_COUNT) return AMBS_ERR_BAD_ARGUMENT;
    row = &ambs__qualities[q];
    if (ambient) {
        ambient->sample_count = row->taps;
        ambient->samples = row->set ? ambs_sample_set(row->set) : NULL;
        ambient->interleave = row->interleave;
        ambient->half_resolution = row->half;
    }
    if (blur) {
        blur->shape = row->shape;
        blur->depth_aware = row->depth_aware;
    }
    return AMBS_OK;
}

AMBSHADOW_DEF const char *ambs_quality_name(ambs_quality q)
{
    return (int)q < 0 || q >= AMBS_QUALITY_COUNT ? NULL : ambs__qualities[q].name;
}

AMBSHADOW_DEF const char *ambs_quality_description(ambs_quality q)
{
    return (int)q < 0 || q >= AMBS_QUALITY_COUNT ? NULL : ambs__qualities[q].what;
}

/* ---- the converged reference ------------------------------------------------ */

/* share[(qy - qy0) * nx + qx - qx0]: the part of the unit disc's area whose
   point s lands on offset q = floor(offset + s * spread + 0.5), in double:
   s_x in 1024 strips per cell column (midpoints), each strip's chord
   split exactly between the cells it crosses. */
static void ambs__disc_shares(double ox, double sx, double oy, double sy, int qx0, int nx, int qy0, int ny,
                              double *share)
{
    long strips = 1024L * nx, i;
    double total = 0.0, step = 2.0 / (double)strips;
    int j;
    memset(share, 0, sizeof(double) * (size_t)nx * (size_t)ny);
    for (i = 0; i < strips; ++i) {
        double s = -1.0 + ((double)i + 0.5) * step, chord = sqrt(1.0 - s * s);
        int qx = (int)floor(ox + s * sx + 0.5) - qx0;
        double *col = share + ambs__clamp(qx, 0, nx - 1);
        if (sy == 0.0) {
            col[(size_t)ambs__clamp((int)floor(oy + 0.5) - qy0, 0, ny - 1) * (size_t)nx] += 2.0 * chord * step;
            continue;
        }
        for (j = 0; j < ny; ++j) { /* the chord's length inside cell row j, in s units */
            double lo = ((double)(qy0 + j) - 0.5 - oy) / sy, hi = ((double)(qy0 + j) + 0.5 - oy) / sy;
            lo = lo < -chord ? -chord : lo;
            hi = hi > chord ? chord : hi;
            if (hi > lo) col[(size_t)j * (size_t)nx] += (hi - lo) * step;
        }
    }
    for (j = 0; j < nx * ny; ++j) total += share[j];
    for (j = 0; j < nx * ny; ++j) share[j] /= total;
}

static ambs_result ambs__ambient_converged(const ambs_ambient_params *params,
    const unsigned char *depth, int width, int height, int depth_stride,
    float *out, int out_stride)
{
    const int fs = (int)sizeof(float);
    ambs_ambient_params p;
    ambs_ambient_plan plan;
    size_t ds, os;
    ambs_result r;
    double *share, *acc;
    int qx0, qy0, nx, ny, x, y, q;
    if (!params) return AMBS_ERR_NULL_POINTER;
    p = *params;
    /* the reference is of the full-size geometry, whatever set it replaces */
    p.sample_count = AMBS_SEED_SAMPLE_COUNT;
    p.samples = NULL;
    p.interleave = 0;
    p.half_resolution = 0;
    if ((r = ambs_ambient_plan_init(&plan, &p)) != AMBS_OK) return r;
    if (p.spread_x > 256.0f || p.spread_y > 256.0f) return AMBS_ERR_BAD_SPREAD;
    if ((r = ambs__check_image(depth, width, height, depth_stride, 1, 1, &ds)) != AMBS_OK ||
        (r = ambs__check_image(out, width, height, out_stride, fs, fs, &os)) != AMBS_OK)
        return r;
    if (ambs__overlap(depth, ds, 1, out, os, fs, width, height)) return AMBS_ERR_OVERLAP;
    qx0 = (int)floor((double)p.offset_x - (double)p.spread_x + 0.5);
    qy0 = (int)floor((double)p.offset_y - (double)p.spread_y + 0.5);
    nx = (int)floor((double)p.offset_x + (double)p.spread_x + 0.5) - qx0 + 1;
    ny = (int)floor((double)p.offset_y + (double)p.spread_y + 0.5) - qy0 + 1;
    share = (double *)AMBSHADOW_MALLOC(sizeof(double) * ((size_t)nx * (size_t)ny + (size_t)width));
    if (!share) return AMBS_ERR_OUT_OF_MEMORY;
    acc = share + (size_t)nx * (size_t)ny;
    ambs__disc_shares(p.offset_x, p.spread_x, p.offset_y, p.spread_y, qx0, nx, qy0, ny, share);
    for (y = 0; y < height; ++y) {
        const unsigned char *base = depth + (size_t)y * ds;
        float *row = (float *)(void *)((unsigned char *)out + (size_t)y * os);
        memset(acc, 0, sizeof(double) * (size_t)width);
        for (q = 0; q < nx * ny; ++q) { /* section 8's darkness of the offset, by its share */
            const unsigned char *src = depth + (size_t)ambs__clamp(y + qy0 + q / nx, 0, height - 1) * ds;
            int dx = qx0 + q % nx;
            if (share[q] == 0.0) continue;
            for (x = 0; x < width; ++x) {
                int level = plan.level_of[src[ambs__clamp(x + dx, 0, width - 1)]] - plan.level_of[base[x]];
                if (level >= plan.level_min && level <= plan.level_max)
                    acc[x] += share[q] * ((double)plan.cutoff_q - 1024.0 * level / plan.layer_spacing);
            }
        }
        for (x = 0; x < width; ++x) { /* 16 samples' worth, in levels */
            double a = 255.0 - 16.0 * acc[x] / 256.0;
            row[x] = (float)(a < 0.0 ? 0.0 : a);
        }
    }
    AMBSHADOW_FREE(share);
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_ambient_converged(
    const ambs_ambient_params *params, ambs_image depth, ambs_image out)
{
    if (!ambs__image_fits(out, depth, 0))
        return AMBS_ERR_BAD_SIZE;
    return ambs__ambient_converged(params, (const unsigned char *)depth.pixels, depth.width, depth.height,
        depth.stride, (float *)out.pixels, out.stride);
}

static ambs_result ambs__measure_error(const unsigned char *map, int map_stride,
    const float *ref, int ref_stride, int width, int height, ambs_error *out)
{
    const int fs = (int)sizeof(float);
    size_t ms, rs;
    ambs_result r;
    double sum = 0.0, sq = 0.0, shaded = 0.0;
    int x, y;
    if (!out) return AMBS_ERR_NULL_POINTER;
    if ((r = ambs__check_image(map, width, height, map_stride, 1, 1, &ms)) != AMBS_OK ||
        (r = ambs__check_image(ref, width, height, ref_stride, fs, fs, &rs)) != AMBS_OK)
        return r;
    if (ambs__overlaps_image(out, sizeof *out, map, ms, 1, width, height) ||
        ambs__overlaps_image(out, sizeof *out, ref, rs, fs, width, height))
        return AMBS_ERR_OVERLAP; /* out is written as the maps are read */
    memset(out, 0, sizeof *out);
    for (y = 0; y < height; ++y)
        for (x = 0; x < width; ++x) {
            double v = map[(size_t)y * ms + (size_t)x], f = *ambs__f32_at(ref, rs, x, y), d = v > f ? v - f : f - v;
            /* a NaN in the reference makes every figure NaN: max keeps the
               first NaN (no later compare can replace it), the sums carry
               it, and the pixel counts as shaded */
            if (out->max_abs == out->max_abs && !(d <= out->max_abs)) out->max_abs = d;
            sum += d;
            sq += d * d;
            if (v < 255.0 || !(f >= 255.0)) {
                shaded += d;
                ++out->shaded_pixels;
            }
        }
    out->mean_abs = sum / ((double)width * height);
    out->psnr_db = sq != sq ? sq : sq > 0.0 ? 10.0 * log10(255.0 * 255.0 * (double)width * height / sq) : 999.0;
    out->shaded_mean_abs = out->shaded_pixels ? shaded / (double)out->shaded_pixels : 0.0;
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_measure_error(ambs_image map, ambs_image ref, ambs_error *out)
{
    if (!ambs__image_fits(ref, map, 0))
        return AMBS_ERR_BAD_SIZE;
    return ambs__measure_error((const unsigned char *)map.pixels, map.stride, (const float *)ref.pixels,
        ref.stride, map.width, map.height, out);
}

/* ==========================================================================
   [10] GL: the shaders, the context, the passes
   Inside: the GL names this header uses, the GLSL text of every pass
   (ambs__glsl[], one entry per ambs_gl_shader_id), the context (programs
   compiled at ambs_gl_create, targets, the caller's state saved and
   restored), each pass's driver (ambs__gl_ambient_pass, ambs__gl_blur_passes,
   ambs__gl_composite_pass) and the public calls.
   Tests: tests/test_gl.c (GL == CPU, state kept), test_glsl (glslang),
   tests/web (WebGL2 in Chromium).
   ========================================================================== */

#ifndef AMBSHADOW_NO_GL

#if defined(_WIN32) && !defined(__CYGWIN__)
#define AMBS__APIENTRY __stdcall
#else
#define AMBS__APIENTRY
#endif

/* The GL functions the helpers call: return type, name without "gl",
   parameter list. One list makes the pointer types, the table and both
   ways of filling it. GL types are spelled out (GLuint = unsigned int,
   GLenum = unsigned int, GLsizei = int, GLboolean = unsigned char). */
#define AMBS__GL_FUNCTIONS(X)                                                              \
    X(void, ActiveTexture, (unsigned int texture))                                         \
    X(void, AttachShader, (unsigned int program, unsigned int shader))                     \
    X(void, BindFramebuffer, (unsigned int target, unsigned int fb))                       \
    X(void, BindSampler, (unsigned int unit, unsigned int sampler))                        \
    X(void, GenSamplers, (int n, unsigned int *samplers))                                  \
    X(void, DeleteSamplers, (int n, const unsigned int *samplers))                         \
    X(void, SamplerParameteri, (unsigned int sampler, unsigned int pname, int param))      \
    X(void, BindTexture, (unsigned int target, unsigned int texture))                      \
    X(void, BindVertexArray, (unsigned int vao))                                           \
    X(void, BindBuffer, (unsigned int target, unsigned int buffer))                        \
    X(void, BlendEquationSeparate, (unsigned int rgb, unsigned int alpha))                 \
    X(void, BlendFuncSeparate, (unsigned int sr, unsigned int dr, unsigned int sa, unsigned int da)) \
    X(unsigned int, CheckFramebufferStatus, (unsigned int target))                         \
    X(void, ClearBufferfv, (unsigned int buffer, int drawbuffer, const float *value))      \
    X(void, ColorMask, (unsigned char r, unsigned char g, unsigned char b, unsigned char a)) \
    X(void, CompileShader, (unsigned int shader))                                          \
    X(unsigned int, CreateProgram, (void))                                                 \
    X(unsigned int, CreateShader, (unsigned int type))                                     \
    X(void, DeleteFramebuffers, (int n, const unsigned int *fbs))                          \
    X(void, DeleteProgram, (unsigned int program))                                         \
    X(void, DeleteShader, (unsigned int shader))                                           \
    X(void, DeleteTextures, (int n, const unsigned int *textures))                         \
    X(void, DeleteVertexArrays, (int n, const unsigned int *vaos))                         \
    X(void, Disable, (unsigned int cap))                                                   \
    X(void, DrawArrays, (unsigned int mode, int first, int count))                         \
    X(void, DrawBuffers, (int n, const unsigned int *bufs))                                \
    X(void, Enable, (unsigned int cap))                                                    \
    X(void, FramebufferTexture2D, (unsigned int target, unsigned int attachment,           \
                                   unsigned int textarget, unsigned int texture, int level)) \
    X(void, GenFramebuffers, (int n, unsigned int *fbs))                                   \
    X(void, GenTextures, (int n, unsigned int *textures))                                  \
    X(void, GenVertexArrays, (int n, unsigned int *vaos))                                  \
    X(void, GetBooleanv, (unsigned int pname, unsigned char *data))                        \
    X(void, GetIntegerv, (unsigned int pname, int *data))                                  \
    X(void, GetProgramInfoLog, (unsigned int program, int size, int *len, char *log))      \
    X(void, GetProgramiv, (unsigned int program, unsigned int pname, int *value))          \
    X(void, GetShaderInfoLog, (unsigned int shader, int size, int *len, char *log))        \
    X(void, GetShaderiv, (unsigned int shader, unsigned int pname, int *value))            \
    X(const unsigned char *, GetString, (unsigned int name))                               \
    X(int, GetUniformLocation, (unsigned int program, const char *name))                   \
    X(unsigned char, IsBuffer, (unsigned int buffer))                                      \
    X(unsigned char, IsEnabled, (unsigned int cap))                                        \
    X(unsigned char, IsFramebuffer, (unsigned int fb))                                     \
    X(unsigned char, IsProgram, (unsigned int program))                                    \
    X(unsigned char, IsSampler, (unsigned int sampler))                                    \
    X(unsigned char, IsTexture, (unsigned int texture))                                    \
    X(unsigned char, IsVertexArray, (unsigned int vao))                                    \
    X(void, LinkProgram, (unsigned int program))                                           \
    X(void, PixelStorei, (unsigned int pname, int param))                                  \
    X(void, ReadBuffer, (unsigned int mode))                                               \
    X(void, ReadPixels, (int x, int y, int w, int h, unsigned int format, unsigned int type, void *px)) \
    X(void, ShaderSource, (unsigned int shader, int count, const char *const *src, const int *len)) \
    X(void, TexImage2D, (unsigned int target, int level, int internal, int w, int h, int border, \
                         unsigned int format, unsigned int type, const void *px))          \
    X(void, TexParameteri, (unsigned int target, unsigned int pname, int param))           \
    X(void, TexSubImage2D, (unsigned int target, int level, int x, int y, int w, int h,    \
                            unsigned int format, unsigned int type, const void *px))       \
    X(void, Uniform1f, (int loc, float v))                                                 \
    X(void, Uniform1fv, (int loc, int n, const float *v))                                  \
    X(void, Uniform1i, (int loc, int v))                                                   \
    X(void, Uniform1iv, (int loc, int n, const int *v))                                    \
    X(void, Uniform2i, (int loc, int a, int b))                                            \
    X(void, Uniform2iv, (int loc, int n, const int *v))                                    \
    X(void, Uniform4iv, (int loc, int n, const int *v))                                    \
    X(void, Uniform2fv, (int loc, int n, const float *v))                                  \
    X(void, Uniform3i, (int loc, int a, int b, int c))                                     \
    X(void, Uniform4i, (int loc, int a, int b, int c, int d))                              \
    X(void, UseProgram, (unsigned int program))                                            \
    X(void, Viewport, (int x, int y, int w, int h))

/* Desktop GL's own, absent from GLES: may stay NULL (then unused). */
#define AMBS__GL_DESKTOP_FUNCTIONS(X) X(void, PolygonMode, (unsigned int face, unsigned int mode))

/* Per draw buffer (GL 3.0; blend functions GL 4.0; GLES 3.2) and per
   viewport (GL 4.1): may stay NULL, and are called only where the
   context's version has them (ambs__gl_indexed), so that the caller's
   state at other buffers and viewports than the first comes back too. */
#define AMBS__GL_INDEXED_FUNCTIONS(X)                                                      \
    X(void, GetBooleani_v, (unsigned int target, unsigned int index, unsigned char *data)) \
    X(void, GetIntegeri_v, (unsigned int target, unsigned int index, int *data))           \
    X(void, GetFloati_v, (unsigned int target, unsigned int index, float *data))           \
    X(unsigned char, IsEnabledi, (unsigned int cap, unsigned int index))                   \
    X(void, Enablei, (unsigned int cap, unsigned int index))                               \
    X(void, Disablei, (unsigned int cap, unsigned int index))                              \
    X(void, ColorMaski, (unsigned int buf, unsigned char r, unsigned char g, unsigned char b, unsigned char a)) \
    X(void, BlendFuncSeparatei, (unsigned int buf, unsigned int sr, unsigned int dr, unsigned int sa, unsigned int da)) \
    X(void, BlendEquationSeparatei, (unsigned int buf, unsigned int rgb, unsigned int alpha)) \
    X(void, ViewportIndexedf, (unsigned int index, float x, float y, float w, float h))

#define AMBS__GL_MEMBER(ret, name, args) ret (AMBS__APIENTRY *name) args;
typedef struct ambs__gl_table {
    AMBS__GL_FUNCTIONS(AMBS__GL_MEMBER)
    AMBS__GL_DESKTOP_FUNCTIONS(AMBS__GL_MEMBER)
    AMBS__GL_INDEXED_FUNCTIONS(AMBS__GL_MEMBER)
} ambs__gl_table;
#undef AMBS__GL_MEMBER

/* GL enum values (from the GL registry; the same in GL 3.3 and GLES 3.0). */
enum {
    AMBS__GL_ZERO = 0, AMBS__GL_ONE = 1, AMBS__GL_TRIANGLES = 0x0004, AMBS__GL_TRIANGLE_STRIP = 0x0005,
    AMBS__GL_SRC_ALPHA = 0x0302, AMBS__GL_ONE_MINUS_SRC_ALPHA = 0x0303, AMBS__GL_CULL_FACE = 0x0B44,
    AMBS__GL_DEPTH_TEST = 0x0B71, AMBS__GL_STENCIL_TEST = 0x0B90, AMBS__GL_VIEWPORT = 0x0BA2,
    AMBS__GL_DITHER = 0x0BD0, AMBS__GL_BLEND = 0x0BE2, AMBS__GL_SCISSOR_TEST = 0x0C11,
    AMBS__GL_COLOR_WRITEMASK = 0x0C23, AMBS__GL_UNPACK_ROW_LENGTH = 0x0CF2,
    AMBS__GL_UNPACK_SKIP_ROWS = 0x0CF3, AMBS__GL_UNPACK_SKIP_PIXELS = 0x0CF4,
    AMBS__GL_UNPACK_ALIGNMENT = 0x0CF5, AMBS__GL_PACK_ROW_LENGTH = 0x0D02,
    AMBS__GL_PACK_SKIP_ROWS = 0x0D03, AMBS__GL_PACK_SKIP_PIXELS = 0x0D04,
    AMBS__GL_PACK_ALIGNMENT = 0x0D05, AMBS__GL_MAX_TEXTURE_SIZE = 0x0D33, AMBS__GL_TEXTURE_2D = 0x0DE1, AMBS__GL_UNSIGNED_BYTE = 0x1401,
    AMBS__GL_FLOAT = 0x1406, AMBS__GL_COLOR = 0x1800, AMBS__GL_RED = 0x1903, AMBS__GL_RGBA = 0x1908,
    AMBS__GL_VERSION = 0x1F02, AMBS__GL_NEAREST = 0x2600, AMBS__GL_TEXTURE_MAG_FILTER = 0x2800,
    AMBS__GL_TEXTURE_MIN_FILTER = 0x2801, AMBS__GL_TEXTURE_WRAP_S = 0x2802,
    AMBS__GL_TEXTURE_WRAP_T = 0x2803, AMBS__GL_FUNC_ADD = 0x8006, AMBS__GL_BLEND_EQUATION_RGB = 0x8009,
    AMBS__GL_RGBA8 = 0x8058, AMBS__GL_TEXTURE_BINDING_2D = 0x8069, AMBS__GL_SKIP_IMAGES = 0x806D,
    AMBS__GL_IMAGE_HEIGHT = 0x806E, AMBS__GL_BLEND_DST_RGB = 0x80C8, AMBS__GL_BLEND_SRC_RGB = 0x80C9,
    AMBS__GL_BLEND_DST_ALPHA = 0x80CA, AMBS__GL_BLEND_SRC_ALPHA = 0x80CB,
    AMBS__GL_CLAMP_TO_EDGE = 0x812F, AMBS__GL_R8 = 0x8229, AMBS__GL_R32F = 0x822E,
    AMBS__GL_TEXTURE0 = 0x84C0, AMBS__GL_ACTIVE_TEXTURE = 0x84E0, AMBS__GL_VERTEX_ARRAY_BINDING = 0x85B5,
    AMBS__GL_BLEND_EQUATION_ALPHA = 0x883D, AMBS__GL_ARRAY_BUFFER = 0x8892,
    AMBS__GL_ARRAY_BUFFER_BINDING = 0x8894, AMBS__GL_PIXEL_PACK_BUFFER = 0x88EB,
    AMBS__GL_PIXEL_UNPACK_BUFFER = 0x88EC, AMBS__GL_PIXEL_PACK_BUFFER_BINDING = 0x88ED,
    AMBS__GL_PIXEL_UNPACK_BUFFER_BINDING = 0x88EF, AMBS__GL_SAMPLER_BINDING = 0x8919,
    AMBS__GL_FRAGMENT_SHADER = 0x8B30, AMBS__GL_VERTEX_SHADER = 0x8B31,
    AMBS__GL_COMPILE_STATUS = 0x8B81, AMBS__GL_LINK_STATUS = 0x8B82, AMBS__GL_INFO_LOG_LENGTH = 0x8B84,
    AMBS__GL_CURRENT_PROGRAM = 0x8B8D, AMBS__GL_DRAW_FRAMEBUFFER_BINDING = 0x8CA6,
    AMBS__GL_READ_FRAMEBUFFER = 0x8CA8, AMBS__GL_DRAW_FRAMEBUFFER = 0x8CA9,
    AMBS__GL_READ_FRAMEBUFFER_BINDING = 0x8CAA, AMBS__GL_FRAMEBUFFER_COMPLETE = 0x8CD5,
    /* desktop GL only */
    AMBS__GL_FRONT_AND_BACK = 0x0408, AMBS__GL_POLYGON_MODE = 0x0B40, AMBS__GL_COLOR_LOGIC_OP = 0x0BF2,
    AMBS__GL_UNPACK_SWAP_BYTES = 0x0CF0, AMBS__GL_UNPACK_LSB_FIRST = 0x0CF1, AMBS__GL_PACK_SWAP_BYTES = 0x0D00,
    AMBS__GL_PACK_LSB_FIRST = 0x0D01, AMBS__GL_FILL = 0x1B02,
    AMBS__GL_COLOR_ATTACHMENT0 = 0x8CE0, AMBS__GL_COLOR_ATTACHMENT1 = 0x8CE1,
    AMBS__GL_FRAMEBUFFER = 0x8D40, AMBS__GL_RASTERIZER_DISCARD = 0x8C89,
    /* GL 3.0 / 4.1, GLES 3.0 */
    AMBS__GL_MAX_DRAW_BUFFERS = 0x8824, AMBS__GL_MAX_VIEWPORTS = 0x825B
};

/* ---- the shaders -------------------------------------------------------- */
/* The array sizes come from the C limits: "64" from AMBS_MAX_SAMPLES. */
#define AMBS__STR2(x) #x
#define AMBS__STR(x) AMBS__STR2(x)

/* Every fragment shader works on whole texels (texelFetch at integer
   coordinates, or texture() at texel centres through the context's
   NEAREST / CLAMP_TO_EDGE sampler) and on 8-bit levels as ints or as
   floats holding integers below 2^24, so the arithmetic is the CPU
   reference's, result for result. */

static const char ambs__glsl_common[] =
    "int ambs_level(float v) { return int(floor(v * 255.0 + 0.5)); }\n"
    /* (x + 127) / 255 for 0 <= x <= 65025 (the CPU's identity, checked for
       every x there): shifts, where a division is many instructions on a
       software rasteriser */
    "int ambs_div255(int x) { x += 128; return (x + (x >> 8)) >> 8; }\n"
    /* floor(n / d) for 0 <= n < 2^30, d >= 1 and a quotient below 2^15,
       without an integer division (a software rasteriser's is a loop a
       lane, and it runs on both sides of a uniform branch): the float
       quotient (n rounded to 24 bits, GLSL's division within 2.5 ulp: within
       0.02 here) is the answer or one off, and one exact integer step
       either way mends it */
    "int ambs_idiv(int n, int d) {\n"
    "    int q = int(float(n) / float(d));\n"
    "    return q + int((q + 1) * d <= n) - int(q * d > n);\n"
    "}\n"
    "ivec4 ambs_idiv(ivec4 n, int d) {\n"
    "    ivec4 q = ivec4(vec4(n) / float(d));\n"
    "    return q + ivec4(lessThanEqual((q + 1) * d, n)) - ivec4(greaterThan(q * d, n));\n"
    "}\n";

static const char *const ambs__glsl[AMBS_GL_SHADER_COUNT] = {
    /* AMBS_GL_VS_FULLSCREEN: one triangle over the viewport, no buffers.
       The ambient's program with live offsets over the depth window defines
       AMBS_VTAPS: then each tap's window coordinate comes interpolated, two
       a vector (llvmpipe samples at an interpolated coordinate much faster
       than at one a uniform moves: the 16-tap ambient at 1080p took 35 ms
       with its offsets uniforms, 27 ms as varyings, before the window): the
       fragment's x scaled to the window's texels (u_window_scale) plus the
       tap's u_window_tap. */
    "#ifdef AMBS_VTAPS\n"
    "uniform float u_window_scale;\n"
    "uniform vec2 u_window_tap[2 * AMBS_VTAPS];\n"
    "out vec4 v_tap[AMBS_VTAPS];\n"
    "#endif\n"
    "void main() {\n"
    "    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));\n"
    "#ifdef AMBS_VTAPS\n"
    "    vec2 uv = (p * 0.5 + 0.5) * vec2(u_window_scale, 1.0);\n"
    "    for (int j = 0; j < AMBS_VTAPS; ++j) v_tap[j] = vec4(uv + u_window_tap[2 * j], uv + u_window_tap[2 * j + 1]);\n"
    "#endif\n"
    "    gl_Position = vec4(p, 0.0, 1.0);\n"
    "}\n",
    /* AMBS_GL_VS_SPRITE: the visible rectangle, screen pixels with +y down.
       Edges lie on pixel boundaries, so coverage of pixel centres is exact. */
    "uniform ivec4 u_rect;\n"
    "uniform ivec2 u_target;\n"
    "void main() {\n"
    "    ivec2 corner = ivec2(gl_VertexID & 1, gl_VertexID >> 1);\n"
    "    vec2 px = vec2(u_rect.xy + corner * u_rect.zw);\n"
    "    gl_Position = vec4(px.x * 2.0 / float(u_target.x) - 1.0,\n"
    "                       1.0 - px.y * 2.0 / float(u_target.y), 0.0, 1.0);\n"
    "}\n",
    /* AMBS_GL_FS_SPRITE_DEPTH: alpha >= 128 writes the layer depth. */
    "uniform sampler2D u_sprite;\n"
    "uniform ivec2 u_origin;\n"
    "uniform ivec2 u_target;\n"
    "uniform float u_layer;\n"
    "uniform ivec4 u_cell;\n" /* the source rectangle in the image, +y down */
    "uniform ivec2 u_flip;\n"
    "out vec4 o_depth;\n"
    "void main() {\n"
    "    ivec2 screen = ivec2(int(gl_FragCoord.x), u_target.y - 1 - int(gl_FragCoord.y));\n"
    "    ivec2 local = screen - u_origin;\n"
    "    vec4 c = texelFetch(u_sprite, u_cell.xy + ivec2(u_flip.x != 0 ? u_cell.z - 1 - local.x : local.x,\n"
    "                                                      u_flip.y != 0 ? u_cell.w - 1 - local.y : local.y), 0);\n"
    "    if (ambs_level(c.a) < 128) discard;\n"
    "    o_depth = vec4(u_layer, 0.0, 0.0, 1.0);\n"
    "}\n",
    /* AMBS_GL_FS_SPRITE_COLOUR_DEPTH: colour "over" (by blending) and depth
       in one draw; the depth target blends with alpha 1 (write) or 0 (keep). */
    "uniform sampler2D u_sprite;\n"
    "uniform ivec2 u_origin;\n"
    "uniform ivec2 u_target;\n"
    "uniform float u_layer;\n"
    "uniform ivec4 u_cell;\n"
    "uniform ivec2 u_flip;\n"
    "layout(location = 0) out vec4 o_colour;\n"
    "layout(location = 1) out vec4 o_depth;\n"
    "void main() {\n"
    "    ivec2 screen = ivec2(int(gl_FragCoord.x), u_target.y - 1 - int(gl_FragCoord.y));\n"
    "    ivec2 local = screen - u_origin;\n"
    "    vec4 c = texelFetch(u_sprite, u_cell.xy + ivec2(u_flip.x != 0 ? u_cell.z - 1 - local.x : local.x,\n"
    "                                                      u_flip.y != 0 ? u_cell.w - 1 - local.y : local.y), 0);\n"
    "    o_colour = c;\n"
    "    o_depth = vec4(u_layer, 0.0, 0.0, ambs_level(c.a) >= 128 ? 1.0 : 0.0);\n"
    "}\n",
    /* AMBS_GL_FS_AMBIENT_U8: the 8-bit model of section 8, in ints. A plan's
       structure (taps a pixel, interleave, half resolution, a layer table)
       is uniforms here, or compiled in: ambs__gl_plan_defines puts it in
       #defines before this text (a loop of constant length, which a
       compiler unrolls). Its values (offsets, levels, cutoff, spacing, the
       pattern) are uniforms either way, so that a plan whose spread,
       offset, threshold or cutoff moves every frame compiles nothing. */
    "uniform sampler2D u_depth;\n"
    "uniform sampler2D u_levels;\n" /* a layer table's level_of, 256 x 1 */
    "uniform ivec2 u_pattern;\n"
    /* the table's depths, and each layer's origin (interleaved), four ints a
       vector: WebGL2 promises only 224 of them to a fragment shader */
    "uniform int u_layer_count;\n"
    "uniform int u_layer_origins;\n" /* 0: no layer's origin is odd (each pixel takes u_pattern's) */
    "uniform ivec4 u_layer_depth[" AMBS__STR(AMBS_MAX_LAYERS) " / 4];\n"
    "uniform ivec4 u_layer_pattern[" AMBS__STR(AMBS_MAX_LAYERS) " / 2];\n"
    "int ambs_layer_depth(int i) { return u_layer_depth[i / 4][i % 4]; }\n"
    "ivec2 ambs_layer_pattern(int i) { ivec4 v = u_layer_pattern[i / 2]; return i % 2 == 0 ? v.xy : v.zw; }\n"
    "uniform ivec2 u_offset[" AMBS__STR(AMBS_MAX_SAMPLES) "];\n" /* in texels, GL rows (half size; the window, past 16 taps) */
    "uniform vec2 u_offset_uv[" AMBS__STR(AMBS_MAX_SAMPLES) "];\n" /* the same / the map's size (full size) */
    "#ifndef AMBS_LMIN\n" /* the values, unless a prepared plan compiles them in */
    "uniform int u_level_min;\n"
    "uniform int u_level_max;\n"
    "uniform int u_cutoff_q;\n"
    "uniform int u_spacing;\n"
    "#define AMBS_OFF(i) u_offset[i]\n"
    "#define AMBS_TAP_UV(i) u_offset_uv[i]\n"
    "#define AMBS_DIV_S(x) ambs_idiv(x, u_spacing)\n"
    "#define AMBS_LMIN u_level_min\n"
    "#define AMBS_LMAX u_level_max\n"
    "#define AMBS_CUTOFF_Q u_cutoff_q\n"
    "#define AMBS_SPACING u_spacing\n"
    "#endif\n"
    "#ifndef AMBS_N\n"
    "uniform int u_count;\n"
    "uniform int u_interleave;\n"
    "uniform int u_half;\n"
    "uniform int u_layered;\n"
    "#define AMBS_N u_count\n"
    "#define AMBS_DIV_N(x) ambs_idiv(x, u_count)\n"
    "#define AMBS_IL (u_interleave != 0)\n"
    "#define AMBS_HALF (u_half != 0)\n"
    "#define AMBS_LAYERED (u_layered != 0)\n"
    "#endif\n"
    "#ifdef AMBS_WINDOW\n" /* full size, one subset, no table: 4 pixels a tap from the depth window */
    "uniform sampler2D u_window;\n" /* texel t of a row: the depths of its pixels t - 3 .. t, clamped */
    "#ifdef AMBS_VTAPS\n" /* tap i's window coordinate, from the vertex shader */
    "in vec4 v_tap[AMBS_VTAPS];\n"
    "#define AMBS_WINDOW_TAP(i) ((i) % 2 == 0 ? v_tap[(i) / 2].xy : v_tap[(i) / 2].zw)\n"
    "#else\n"
    "#define AMBS_WINDOW_TAP(i) ((c0 + vec2(AMBS_OFF(i))) * winv)\n"
    "#endif\n"
    "#endif\n"
    "out vec4 o_ambient;\n"
    /* a depth (level / 255) as the plan compares it: through the layer
       table where there is one */
    "float ambs_mapped(float v) {\n"
    "    return AMBS_LAYERED ? texelFetch(u_levels, ivec2(ambs_level(v), 0), 0).r : v;\n"
    "}\n"
    /* the depth texel of pixel q of the map the plan runs on: half size
       reads the full depth at (2i, 2j) of the CPU's rows (row 0 = top) */
    "ivec2 ambs_depth_texel(ivec2 q, ivec2 full, ivec2 size) {\n"
    "    return AMBS_HALF ? ivec2(2 * q.x, full.y - 1 - 2 * (size.y - 1 - q.y)) : q;\n"
    "}\n"
    /* the level at q, as the plan compares it */
    "float ambs_depth(ivec2 q, ivec2 full, ivec2 size) {\n"
    "    return floor(ambs_mapped(texelFetch(u_depth, ambs_depth_texel(q, full, size), 0).r) * 255.0 + 0.5);\n"
    "}\n"
    /* the listed layer nearest depth level d (a tie: the nearer the viewer) */
    "int ambs_layer_of(int d) {\n"
    "    int layer = 0;\n"
    "    for (int i = 1; i < u_layer_count; ++i) layer += int(2 * d >= ambs_layer_depth(i - 1) + ambs_layer_depth(i));\n"
    "    return layer;\n"
    "}\n"
    /* pixel p's casting taps, n, and their level differences' sum / 255 */
    "vec2 ambs_sums(ivec2 p, ivec2 full, ivec2 size) {\n"
    /* interleaved: the subset of the pixel's CPU coordinates (row 0 = top),
       from the origin of the layer of its own depth */
    "    int first = 0;\n"
    "    if (AMBS_IL) {\n"
    "        ivec2 own = ambs_depth_texel(p, full, size);\n"
    "        ivec2 o = u_layer_origins == 0 ? u_pattern\n"
    "                  : u_pattern + ambs_layer_pattern(ambs_layer_of(ambs_level(texelFetch(u_depth, own, 0).r)));\n"
    "        first = AMBS_N * (((p.x + o.x) & 1) + 2 * ((size.y - 1 - p.y + o.y) & 1));\n"
    "    }\n"
    /* levels as floats: integers below 2^24, so every sum and compare is
       exact, and no int conversion or branch per tap */
    "    float nf = 0.0;\n"
    "    float lf = 0.0;\n"
    "    if (AMBS_HALF) {\n"
    /* half size: whole levels, clamped in the half-size map */
    "        float base = ambs_depth(p, full, size);\n"
    "        for (int i = 0; i < AMBS_N; ++i) {\n"
    "            ivec2 q = clamp(p + AMBS_OFF(first + i), ivec2(0), size - 1);\n"
    "            float level = ambs_depth(q, full, size) - base;\n"
    "            float c = float(level >= float(AMBS_LMIN) && level <= float(AMBS_LMAX));\n"
    "            nf += c;\n"
    "            lf += c * level;\n"
    "        }\n"
    "        lf /= 255.0;\n"
    "    } else {\n"
    /* full size: the seed's own per-tap work. A lookup at a texel centre
       through the context's NEAREST / CLAMP_TO_EDGE sampler is the clamped
       texel; differences of levels / 255 are compared half a level from
       the bounds and summed (64 taps err by far less than half a level),
       so n and the level sum come out exact */
    "        vec2 inv = 1.0 / vec2(full), uv = (vec2(p) + 0.5) * inv;\n"
    "        float base = ambs_mapped(texelFetch(u_depth, p, 0).r);\n"
    "        float lo = (float(AMBS_LMIN) - 0.5) / 255.0, hi = (float(AMBS_LMAX) + 0.5) / 255.0;\n"
    "        for (int i = 0; i < AMBS_N; ++i) {\n"
    "            float d = ambs_mapped(texture(u_depth, uv + AMBS_TAP_UV(first + i)).r) - base;\n"
    "            float c = float(d > lo && d < hi);\n"
    "            nf += c;\n"
    "            lf += c * d;\n"
    "        }\n"
    "    }\n"
    "    return vec2(nf, lf);\n"
    "}\n", /* its finish and main follow: ambs__glsl_ambient_main */
    /* AMBS_GL_FS_AMBIENT_F32: the seed's float expressions; a layer table
       maps each depth as ambs__layer_depth does, the same operations in the
       same order (u_layers: the levels L_i). */
    "uniform sampler2D u_depth;\n"
    "uniform int u_layer_count;\n"
    "uniform float u_layers[" AMBS__STR(AMBS_MAX_LAYERS) "];\n"
    "uniform int u_count;\n"
    "uniform ivec2 u_offset[" AMBS__STR(AMBS_MAX_SAMPLES) "];\n"
    "uniform float u_threshold;\n"
    "uniform float u_cutoff;\n"
    "uniform float u_depth_scale;\n"
    "uniform float u_tap_weight;\n"
    "uniform int u_interleave;\n"
    "uniform ivec2 u_pattern;\n"
    "uniform ivec4 u_layer_pattern[" AMBS__STR(AMBS_MAX_LAYERS) " / 2];\n" /* each layer's origin, two a vector */
    "uniform int u_layer_origins;\n" /* 0: no layer's origin is odd */
    "ivec2 ambs_layer_pattern(int i) { ivec4 v = u_layer_pattern[i / 2]; return i % 2 == 0 ? v.xy : v.zw; }\n"
    "out vec4 o_ambient;\n"
    /* the listed layer nearest depth d (a tie: the nearer the viewer), as ambs__layer_of */
    "int ambs_layer_of(float d) {\n"
    "    int layer = 0;\n"
    "    for (int i = 1; i < u_layer_count; ++i) layer += int(2.0 * (d * 255.0) >= u_layers[i - 1] + u_layers[i]);\n"
    "    return layer;\n"
    "}\n"
    "float ambs_layer_depth(float d) {\n"
    "    if (u_layer_count == 0) return d;\n"
    "    float level = d * 255.0;\n"
    "    if (!(level > u_layers[0])) return 0.0;\n"
    "    if (level >= u_layers[u_layer_count - 1]) return float(4 * (u_layer_count - 1)) / 255.0;\n"
    "    int i = 0;\n" /* the layers at or below d, counted in a loop of uniform length (no
                         data-dependent exit: SwiftShader's WebGL got one wrong) */
    "    for (int j = 1; j < u_layer_count - 1; ++j) i += int(level >= u_layers[j]);\n"
    "    return (4.0 * float(i) + 4.0 * (level - u_layers[i]) / (u_layers[i + 1] - u_layers[i])) / 255.0;\n"
    "}\n"
    "float ambs_ambient_at(ivec2 p, ivec2 size) {\n"
    "    ivec2 o = u_layer_origins == 0 ? u_pattern\n"
    "              : u_pattern + ambs_layer_pattern(ambs_layer_of(texelFetch(u_depth, p, 0).r));\n"
    "    int first = u_interleave != 0 ? u_count * (((p.x + o.x) & 1) + 2 * ((size.y - 1 - p.y + o.y) & 1)) : 0;\n"
    "    float base = ambs_layer_depth(texelFetch(u_depth, p, 0).r);\n"
    "    float ambient = 1.0;\n"
    "    for (int i = 0; i < u_count; ++i) {\n"
    "        ivec2 q = clamp(p + u_offset[first + i], ivec2(0), size - 1);\n"
    "        float diff = (ambs_layer_depth(texelFetch(u_depth, q, 0).r) - base) * u_depth_scale;\n"
    "        if (diff < u_cutoff && diff > u_threshold) ambient -= (u_cutoff - diff) * u_tap_weight;\n"
    "    }\n"
    "    return clamp(ambient, 0.0, 1.0);\n"
    "}\n"
    /* 4 pixels a texel, as the raw ambient is held; past the row's end
       its last pixel again */
    "void main() {\n"
    "    ivec2 size = textureSize(u_depth, 0), f = ivec2(gl_FragCoord.xy);\n"
    "    vec4 v;\n" /* (GLSL ES indexes no output with a variable) */
    "    for (int j = 0; j < 4; ++j) v[j] = ambs_ambient_at(ivec2(min(4 * f.x + j, size.x - 1), f.y), size);\n"
    "    o_ambient = v;\n"
    "}\n",
    /* AMBS_GL_FS_BLUR: one separable pass along u_dir, plain or depth-aware;
       a plan as uniforms or compiled in, as for the ambient. Both passes
       write 4 pixels a texel (BLUR_TMP, AMBIENT: RGBA8, pixels 4X..4X+3 of
       row y in texel X), so that a fetch brings 4 of them: along a row the
       4 pixels' 2R + 4 source texels are fetched once each and weighed for
       all 4 at once (tap t - c of pixel c), down the columns each row is one
       fetch of 4 pixels. Depth-aware, the depth comes the same way, 4
       pixels a texel (AMBS_GL_FS_DEPTH_WINDOW's packed pass): a fetch of
       it for a fetch of the map. Sums as floats: every product and sum is
       an integer below 2^24, so exact. */
    "uniform sampler2D u_src;\n"
    "uniform sampler2D u_depth;\n" /* 4 pixels a texel, as u_src */
    "uniform ivec2 u_dir;\n"
    "uniform ivec2 u_size;\n" /* the map's, in pixels */
    "#ifndef AMBS_TOL\n" /* the values, unless a prepared plan compiles them in */
    "uniform float u_weight[2 * " AMBS__STR(AMBS_MAX_BLUR_RADIUS) " + 1];\n" /* integers 0..65536, exact */
    "uniform int u_tolerance;\n"
    "#define AMBS_W(k) u_weight[k]\n"
    "#define AMBS_TOL u_tolerance\n"
    "#endif\n"
    "#ifndef AMBS_R\n" /* the structure (radius, depth-aware) compiled in, or uniforms */
    "uniform int u_radius;\n"
    "uniform int u_aware;\n"
    "#define AMBS_R u_radius\n"
    "#define AMBS_AWARE (u_aware != 0)\n"
    "#endif\n"
    "#ifndef AMBS_ALONG_ROWS\n" /* the direction: compiled in beside the structure, or u_dir */
    "#define AMBS_ALONG_ROWS (u_dir.x != 0)\n"
    "#endif\n"
    "out vec4 o_value;\n"
    "float ambs_w_at(int k) { return k >= 0 && k <= 2 * AMBS_R ? AMBS_W(k) : 0.0; }\n"
    "vec4 ambs_w4(int t) { return vec4(ambs_w_at(t), ambs_w_at(t - 1), ambs_w_at(t - 2), ambs_w_at(t - 3)); }\n"
    "void main() {\n"
    /* taps at texel centres through the context's NEAREST / CLAMP_TO_EDGE
       sampler: the clamped texels with no clamp a tap (on a software
       rasteriser cheaper than texelFetch, too) */
    "    vec2 inv = 1.0 / vec2(u_size), tinv = 1.0 / vec2(textureSize(u_src, 0));\n"
    "    ivec2 p = ivec2(gl_FragCoord.xy);\n"
    "    float y0 = float(p.y) + 0.5;\n"
    "    vec4 centre = vec4(0.0);\n"
    "    if (AMBS_AWARE) centre = floor(texture(u_depth, vec2(float(p.x) + 0.5, y0) * tinv) * 255.0 + 0.5);\n"
    "    vec4 sum = vec4(0.0);\n"
    "    vec4 wsum = vec4(0.0);\n"
    "    bool aware = AMBS_AWARE;\n" /* and some tap may lie across a depth edge */
    "    if (AMBS_ALONG_ROWS) {\n"
    /* along the row: taps t = 0 .. 2R + 3 are pixels 4 p.x - R + t, in
       texels p.x + k0 .. p.x + k1 of the raw ambient (4 pixels a texel),
       each fetched once; left of the row its first pixel, right of it its
       last (the last texel's padding, and texels past it, replaced) */
    "        int k0 = -((AMBS_R + 3) >> 2), k1 = (AMBS_R + 3) >> 2, last = (u_size.x - 1) & 3;\n"
    "        vec4 tx[2 * ((" AMBS__STR(AMBS_MAX_BLUR_RADIUS) " + 3) >> 2) + 1];\n"
    "        vec4 dx[2 * ((" AMBS__STR(AMBS_MAX_BLUR_RADIUS) " + 3) >> 2) + 1];\n"
    "        for (int k = k0; k <= k1; ++k) {\n"
    "            vec2 q = vec2(float(p.x + k) + 0.5, y0) * tinv;\n"
    "            vec4 v = floor(texture(u_src, q) * 255.0 + 0.5);\n"
    "            bvec4 past = greaterThan(vec4(4 * (p.x + k)) + vec4(0.0, 1.0, 2.0, 3.0), vec4(float(u_size.x - 1)));\n"
    "            v = p.x + k < 0 ? vec4(v.x) : v;\n"
    "            tx[k - k0] = mix(v, vec4(v[last]), past);\n"
    "            if (AMBS_AWARE) {\n" /* its depths, clamped the same way */
    "                vec4 d = floor(texture(u_depth, q) * 255.0 + 0.5);\n"
    "                d = p.x + k < 0 ? vec4(d.x) : d;\n"
    "                dx[k - k0] = mix(d, vec4(d[last]), past);\n"
    "            }\n"
    "        }\n"
    "        if (AMBS_AWARE) {\n" /* every depth within the tolerance of every other: every tap kept */
    "            vec4 lo = dx[0], hi = dx[0];\n"
    "            for (int k = 1; k <= k1 - k0; ++k) {\n"
    "                lo = min(lo, dx[k]);\n"
    "                hi = max(hi, dx[k]);\n"
    "            }\n"
    "            aware = max(max(hi.x, hi.y), max(hi.z, hi.w)) - min(min(lo.x, lo.y), min(lo.z, lo.w)) > float(AMBS_TOL);\n"
    "        }\n"
    /* two loops, not a test inside one: llvmpipe ran that test's work on
       every tap (the depth-aware blur 41 against 27 ms at 1080p) */
    "        if (aware)\n"
    "            for (int t = 0; t <= 2 * AMBS_R + 3; ++t) {\n"
    "                int m = t - AMBS_R;\n"
    "                vec4 w = ambs_w4(t) * vec4(lessThanEqual(abs(vec4(dx[(m >> 2) - k0][m & 3]) - centre), vec4(float(AMBS_TOL))));\n"
    "                wsum += w;\n"
    "                sum += w * tx[(m >> 2) - k0][m & 3];\n"
    "            }\n"
    "        else\n"
    "            for (int t = 0; t <= 2 * AMBS_R + 3; ++t) {\n"
    "                int m = t - AMBS_R;\n"
    "                sum += ambs_w4(t) * tx[(m >> 2) - k0][m & 3];\n"
    "            }\n"
    "    } else {\n" /* down the columns, 4 pixels a fetch; GL row p.y + k is the CPU's row y - k */
    "        float x = (float(p.x) + 0.5) * tinv.x;\n"
    "        vec4 dy[2 * " AMBS__STR(AMBS_MAX_BLUR_RADIUS) " + 1];\n"
    "        if (AMBS_AWARE) {\n" /* as along the rows: every tap kept, or the kept ones summed */
    "            vec4 lo = centre, hi = centre;\n"
    "            for (int k = -AMBS_R; k <= AMBS_R; ++k) {\n"
    "                dy[k + AMBS_R] = floor(texture(u_depth, vec2(x, (y0 + float(k)) * inv.y)) * 255.0 + 0.5);\n"
    "                lo = min(lo, dy[k + AMBS_R]);\n"
    "                hi = max(hi, dy[k + AMBS_R]);\n"
    "            }\n"
    "            aware = any(greaterThan(hi - lo, vec4(float(AMBS_TOL))));\n"
    "        }\n"
    "        if (aware)\n"
    "            for (int k = -AMBS_R; k <= AMBS_R; ++k) {\n"
    "                vec4 w = AMBS_W(AMBS_R - k) * vec4(lessThanEqual(abs(dy[k + AMBS_R] - centre), vec4(float(AMBS_TOL))));\n"
    "                wsum += w;\n"
    "                sum += w * floor(texture(u_src, vec2(x, (y0 + float(k)) * inv.y)) * 255.0 + 0.5);\n"
    "            }\n"
    "        else\n"
    "            for (int k = -AMBS_R; k <= AMBS_R; ++k)\n"
    "                sum += AMBS_W(AMBS_R - k) * floor(texture(u_src, vec2(x, (y0 + float(k)) * inv.y)) * 255.0 + 0.5);\n"
    "    }\n"
    /* depth-aware: (2 s + q) / (2 q) in floats, as the CPU's vector
       division (no integer division: a software rasteriser's is scalar):
       s / q within 1/4 (any division of at least 16 bits), so e =
       floor(s / q + 3/4) is the quotient or one more, and one more exactly
       where 2 (e q - s) > q, which is exact (e <= 256, e q <= 2^24) */
    "    vec4 e = floor(sum / max(wsum, 1.0) + 0.75);\n"
    "    e -= vec4(greaterThan(2.0 * (e * wsum - sum), wsum));\n"
    "    ivec4 v = aware ? ivec4(e) : (ivec4(sum) + 32768) >> 16;\n"
    "    o_value = vec4(v) / 255.0;\n"
    "}\n",
    /* AMBS_GL_FS_COMPOSITE: section 8's composite, nearest-scaled to the
       viewport. */
    "uniform sampler2D u_colour;\n"
    "uniform sampler2D u_ambient;\n" /* 4 pixels a texel (the blur's) */
    "uniform ivec2 u_size;\n" /* its size in pixels */
    "uniform ivec4 u_view;\n"
    "uniform int u_strength;\n"
    "uniform ivec3 u_tint;\n"
    "out vec4 o_colour;\n"
    "void main() {\n"
    "    ivec2 size = u_size;\n"
    "    ivec2 q = ivec2(gl_FragCoord.xy) - u_view.xy;\n"
    "#ifdef AMBS_SAME_SIZE\n" /* a viewport of the maps' size: pixel q is theirs */
    "    ivec2 p = q;\n"
    "#else\n"
    "    ivec2 p = clamp(ivec2(ambs_idiv(q.x * size.x, u_view.z), ambs_idiv(q.y * size.y, u_view.w)), ivec2(0), size - 1);\n"
    "#endif\n"
    /* texel centres through the context's NEAREST sampler: texture() is
       cheaper than texelFetch on a software rasteriser */
    "    vec2 c0 = vec2(p) + 0.5;\n"
    "    vec4 cf = texture(u_colour, c0 / vec2(size));\n"
    "    ivec4 c = ivec4(floor(cf * 255.0 + 0.5));\n"
    "    int a = ambs_level(texture(u_ambient, vec2(float(p.x >> 2) + 0.5, c0.y) / vec2(textureSize(u_ambient, 0)))[p.x & 3]);\n"
    "#ifdef AMBS_PLAIN\n" /* strength 1 (u_strength 255), black tint: ae = a, f = ae */
    "    ivec3 f = ivec3(a);\n"
    "#else\n"
    "    int ae = 255 - ambs_div255((255 - a) * u_strength);\n"
    "    ivec3 f = ivec3(ae) + ivec3(ambs_div255((255 - ae) * u_tint.r),\n"
    "                                ambs_div255((255 - ae) * u_tint.g),\n"
    "                                ambs_div255((255 - ae) * u_tint.b));\n"
    "#endif\n"
    "    ivec3 o = ivec3(ambs_div255(c.r * f.r), ambs_div255(c.g * f.g), ambs_div255(c.b * f.b));\n"
    "    o_colour = vec4(vec3(o), float(c.a)) / 255.0;\n"
    "}\n",
    /* AMBS_GL_FS_SHOW: a texture as it is, or its red channel as grey (a
       map of 4 pixels a texel, u_packed, its pixel's byte). */
    "uniform sampler2D u_src;\n"
    "uniform ivec4 u_view;\n"
    "uniform int u_grey;\n"
    "uniform int u_packed;\n"
    "uniform ivec2 u_size;\n" /* a packed map's size in pixels */
    "out vec4 o_colour;\n"
    "void main() {\n"
    "    ivec2 size = u_packed != 0 ? u_size : textureSize(u_src, 0);\n"
    "    ivec2 q = ivec2(gl_FragCoord.xy) - u_view.xy;\n"
    "    ivec2 p = clamp(ivec2(ambs_idiv(q.x * size.x, u_view.z), ambs_idiv(q.y * size.y, u_view.w)), ivec2(0), size - 1);\n"
    "    vec4 c = u_packed != 0 ? vec4(texelFetch(u_src, ivec2(p.x >> 2, p.y), 0)[p.x & 3]) : texelFetch(u_src, p, 0);\n"
    "    o_colour = u_grey != 0 ? vec4(c.rrr, 1.0) : c;\n"
    "}\n",
    /* AMBS_GL_FS_UPSAMPLE: section 8's nearest-depth upsample of a half-size
       ambient (u_src) to the full depth's size, in the CPU's rows. */
    "uniform sampler2D u_src;\n"
    "uniform sampler2D u_depth;\n"
    "out vec4 o_value;\n"
    "float ambs_upsampled(ivec2 p, ivec2 full, ivec2 hs) {\n"
    "    int x = p.x, y = full.y - 1 - p.y;\n"
    "    ivec2 c0 = ivec2(x >> 1, y >> 1);\n"
    "    ivec2 c1 = clamp(ivec2((x & 1) != 0 ? c0.x + 1 : c0.x - 1, (y & 1) != 0 ? c0.y + 1 : c0.y - 1), ivec2(0), hs - 1);\n"
    "    float d = floor(texelFetch(u_depth, p, 0).r * 255.0 + 0.5);\n"
    "    ivec2 best = c0;\n"
    "    float best_diff = 256.0;\n"
    "    for (int c = 0; c < 4; ++c) {\n" /* the first nearest wins */
    "        ivec2 cc = ivec2((c & 1) != 0 ? c1.x : c0.x, (c & 2) != 0 ? c1.y : c0.y);\n"
    "        float diff = abs(floor(texelFetch(u_depth, ivec2(2 * cc.x, full.y - 1 - 2 * cc.y), 0).r * 255.0 + 0.5) - d);\n"
    "        if (diff < best_diff) {\n"
    "            best_diff = diff;\n"
    "            best = cc;\n"
    "        }\n"
    "    }\n"
    "    return texelFetch(u_src, ivec2(best.x, hs.y - 1 - best.y), 0).r;\n"
    "}\n"
    /* into the raw ambient, 4 pixels a texel; past the row's end its last
       pixel again */
    "void main() {\n"
    "    ivec2 full = textureSize(u_depth, 0), hs = textureSize(u_src, 0), f = ivec2(gl_FragCoord.xy);\n"
    "    vec4 v;\n" /* (GLSL ES indexes no output with a variable) */
    "    for (int j = 0; j < 4; ++j) v[j] = ambs_upsampled(ivec2(min(4 * f.x + j, full.x - 1), f.y), full, hs);\n"
    "    o_value = v;\n"
    "}\n",
    /* AMBS_GL_FS_GAME_SPRITE: not one the helpers run: the fragment shader
       of a game's own sprite renderer, to copy (section 4): it writes
       colour and depth in one draw into ambs_gl_sprite_framebuffer. Your
       vertex shader gives v_texel, the image texel under the pixel's
       centre (+y down from the image's top, as loaded). */
    "in vec2 v_texel;\n"
    "uniform sampler2D u_image;\n" /* the sprite or its sheet, row 0 = its top */
    "uniform float u_layer;\n"     /* the sprite's depth level / 255 */
    "layout(location = 0) out vec4 o_colour;\n" /* straight alpha, blended "over" */
    "layout(location = 1) out vec4 o_depth;\n"  /* alpha 1 writes the layer, 0 keeps */
    "void main() {\n"
    "    vec4 c = texelFetch(u_image, ivec2(floor(v_texel)), 0);\n"
    "    o_colour = c;\n"
    "    o_depth = vec4(u_layer, 0.0, 0.0, ambs_level(c.a) >= 128 ? 1.0 : 0.0);\n"
    "}\n",
    /* AMBS_GL_FS_DEPTH_WINDOW: the depth as the 8-bit ambient reads it at
       full size, into a target W + 3 texels wide: texel t of a row holds
       the depths of pixels t - 3 .. t of that row (clamped at its ends), so
       that one fetch brings a tap's depths for 4 pixels side by side.
       AMBS_PACKED (the depth-aware blur's): texel t holds pixels 4t ..
       4t + 3, as the maps it blurs, so that a fetch of the depth brings
       the depths of the 4 values a fetch of the map brings. */
    "uniform sampler2D u_depth;\n"
    "out vec4 o_window;\n"
    "void main() {\n"
    "#ifdef AMBS_PACKED\n"
    "    vec2 inv = 1.0 / vec2(textureSize(u_depth, 0)), c = vec2(4.0 * floor(gl_FragCoord.x) + 0.5, gl_FragCoord.y);\n"
    "#else\n"
    "    vec2 inv = 1.0 / vec2(textureSize(u_depth, 0)), c = vec2(gl_FragCoord.x - 3.0, gl_FragCoord.y);\n"
    "#endif\n"
    "    o_window = vec4(texture(u_depth, c * inv).r, texture(u_depth, (c + vec2(1.0, 0.0)) * inv).r,\n"
    "                    texture(u_depth, (c + vec2(2.0, 0.0)) * inv).r, texture(u_depth, (c + vec2(3.0, 0.0)) * inv).r);\n"
    "}\n"};

/* The 8-bit ambient's finish and main, after its table entry: the whole
   text is longer than a C99 string literal may be (4095 bytes). */
static const char ambs__glsl_ambient_main[] =
    /* section 8's finish for 4 pixels: the two divisions split so that each
       quotient is below 2^15 (lsum = S l + r; floor(x / 256N) =
       floor(floor(x / 256) / N)) */
    "ivec4 ambs_finish(vec4 nf, vec4 lf) {\n"
    "    ivec4 n = ivec4(nf);\n"
    "    ivec4 lsum = ivec4(floor(lf * 255.0 + 0.5));\n"
    "    ivec4 l = AMBS_DIV_S(lsum), r = lsum - l * AMBS_SPACING;\n"
    "    ivec4 seed_q = 1024 * l + AMBS_DIV_S(1024 * r + AMBS_SPACING / 2);\n"
    "    ivec4 a = max(ivec4(0), 255 * 256 * AMBS_N - 16 * (n * AMBS_CUTOFF_Q - seed_q));\n"
    "    return AMBS_DIV_N((a + 128 * AMBS_N) >> 8);\n"
    "}\n"
    /* a full-size map is written 4 pixels a texel (the raw ambient's
       layout), a half-size one a pixel a texel */
    "void main() {\n"
    "    ivec2 full = textureSize(u_depth, 0);\n"
    "    ivec2 size = AMBS_HALF ? (full + 1) / 2 : full;\n"
    "    ivec2 f = ivec2(gl_FragCoord.xy);\n"
    "    vec4 nf = vec4(0.0), lf = vec4(0.0);\n"
    "#ifdef AMBS_WINDOW\n"
    /* pixels 4 f.x .. 4 f.x + 3 at once: window texel 4 f.x + 3 + dx holds
       the depths of their taps at dx. Differences of levels / 255, as
       ambs_sums compares them. Past the row's end (its last texel's
       padding) whatever comes out: the blur reads the row's last pixel
       there */
    "    vec2 winv = 1.0 / vec2(textureSize(u_window, 0)), c0 = vec2(4.0 * float(f.x) + 3.5, gl_FragCoord.y);\n"
    "    vec4 base = texture(u_window, c0 * winv);\n"
    "    float lo = (float(AMBS_LMIN) - 0.5) / 255.0, hi = (float(AMBS_LMAX) + 0.5) / 255.0;\n"
    "    for (int i = 0; i < AMBS_N; ++i) {\n"
    "        vec4 d = texture(u_window, AMBS_WINDOW_TAP(i)) - base;\n"
    "        vec4 c = vec4(greaterThan(d, vec4(lo))) * vec4(lessThan(d, vec4(hi)));\n"
    "        nf += c;\n"
    "        lf += c * d;\n"
    "    }\n"
    "#else\n"
    "    for (int j = 0; j < 4; ++j) {\n"
    "        vec2 s = ambs_sums(AMBS_HALF ? f : ivec2(min(4 * f.x + j, size.x - 1), f.y), full, size);\n"
    "        nf[j] = s.x;\n"
    "        lf[j] = s.y;\n"
    "        if (AMBS_HALF) break;\n"
    "    }\n"
    "#endif\n"
    "    o_ambient = vec4(ambs_finish(nf, lf)) / 255.0;\n"
    "}\n";

static int ambs__is_es_version(const char *version_line)
{
    return strstr(version_line, " es") != NULL;
}

/* A shader's whole text, with defines (compiled-in constants) after the
   version and precision lines. */
static int ambs__gl_shader_text(ambs_gl_shader_id id, const char *version_line, const char *defines,
                                char *buf, int size)
{
    static const char precision[] =
        "precision highp float;\nprecision highp int;\nprecision highp sampler2D;\n";
    const char *parts[7];
    size_t len = 0, i;
    int is_fragment = id >= AMBS_GL_FS_SPRITE_DEPTH;
    if ((int)id < 0 || id >= AMBS_GL_SHADER_COUNT || !version_line) return -1;
    parts[0] = version_line;
    parts[1] = "\n";
    parts[2] = ambs__is_es_version(version_line) ? precision : "";
    parts[3] = defines;
    parts[4] = is_fragment ? ambs__glsl_common : "";
    parts[5] = ambs__glsl[id];
    parts[6] = id == AMBS_GL_FS_AMBIENT_U8 ? ambs__glsl_ambient_main : "";
    for (i = 0; i < 7; ++i) {
        size_t n = strlen(parts[i]);
        if (buf && size > 0 && len < (size_t)size - 1) {
            size_t room = (size_t)size - 1 - len;
            memcpy(buf + len, parts[i], n < room ? n : room);
        }
        len += n;
    }
    if (buf && size > 0) buf[len < (size_t)size - 1 ? len : (size_t)size - 1] = 0;
    return (int)len;
}

AMBSHADOW_DEF int ambs_gl_shader_text(ambs_gl_shader_id id, const char *version_line,
                                      char *buf, int size)
{
    return ambs__gl_shader_text(id, version_line, "", buf, size);
}

/* ---- the context --------------------------------------------------------- */

/* The programs: AMBS__PROG_<NAME>, its vertex and fragment shader, and
   what it compiles in. The composite's four, in this order: a target of
   the maps' own size (no scaling) and a plain composite (strength 1, black
   tint: f = a, as the CPU's kernel) each drop arithmetic a pixel. */
#define AMBS__PROGRAMS(X)                                                                   \
    X(SPRITE_DEPTH, AMBS_GL_VS_SPRITE, AMBS_GL_FS_SPRITE_DEPTH, "")                         \
    X(SPRITE_BOTH, AMBS_GL_VS_SPRITE, AMBS_GL_FS_SPRITE_COLOUR_DEPTH, "")                   \
    X(AMBIENT_U8, AMBS_GL_VS_FULLSCREEN, AMBS_GL_FS_AMBIENT_U8, "")                         \
    X(AMBIENT_F32, AMBS_GL_VS_FULLSCREEN, AMBS_GL_FS_AMBIENT_F32, "")                       \
    X(BLUR, AMBS_GL_VS_FULLSCREEN, AMBS_GL_FS_BLUR, "")                                     \
    X(COMPOSITE, AMBS_GL_VS_FULLSCREEN, AMBS_GL_FS_COMPOSITE, "")                           \
    X(COMPOSITE_SAME, AMBS_GL_VS_FULLSCREEN, AMBS_GL_FS_COMPOSITE, "#define AMBS_SAME_SIZE\n") \
    X(COMPOSITE_PLAIN, AMBS_GL_VS_FULLSCREEN, AMBS_GL_FS_COMPOSITE, "#define AMBS_PLAIN\n")  \
    X(COMPOSITE_SAME_PLAIN, AMBS_GL_VS_FULLSCREEN, AMBS_GL_FS_COMPOSITE,                    \
      "#define AMBS_SAME_SIZE\n#define AMBS_PLAIN\n")                                        \
    X(SHOW, AMBS_GL_VS_FULLSCREEN, AMBS_GL_FS_SHOW, "")                                     \
    X(UPSAMPLE, AMBS_GL_VS_FULLSCREEN, AMBS_GL_FS_UPSAMPLE, "")                             \
    X(DEPTH_WINDOW, AMBS_GL_VS_FULLSCREEN, AMBS_GL_FS_DEPTH_WINDOW, "")                     \
    X(DEPTH_PACKED, AMBS_GL_VS_FULLSCREEN, AMBS_GL_FS_DEPTH_WINDOW, "#define AMBS_PACKED\n")
#define AMBS__PROG_ENUM(name, vs, fs, defines) AMBS__PROG_##name,
enum { AMBS__PROGRAMS(AMBS__PROG_ENUM) AMBS__PROG_COUNT };
#undef AMBS__PROG_ENUM

/* The context's textures, by ambs_gl_texture_id: internal format, pixel
   format and type, bytes a pixel on the CPU side, whether it gets a
   framebuffer (R32F need not be renderable in GLES 3.0), whether it is
   half size, and whether it holds 4 one-byte pixels a texel (RGBA8 of
   (W + 3) / 4 texels a row: the ambient's maps). */
typedef struct ambs__gl_format { int internal; unsigned int format, type; int bytes, renderable, half, packed; } ambs__gl_format;
static const ambs__gl_format ambs__gl_formats[AMBS_GL_TEXTURE_COUNT] = {
    {AMBS__GL_RGBA8, AMBS__GL_RGBA, AMBS__GL_UNSIGNED_BYTE, 4, 1, 0, 0}, /* COLOUR       */
    {AMBS__GL_R8, AMBS__GL_RED, AMBS__GL_UNSIGNED_BYTE, 1, 1, 0, 0},     /* DEPTH        */
    {AMBS__GL_R32F, AMBS__GL_RED, AMBS__GL_FLOAT, 4, 0, 0, 0},           /* DEPTH_F32    */
    {AMBS__GL_RGBA8, AMBS__GL_RGBA, AMBS__GL_UNSIGNED_BYTE, 1, 1, 0, 1}, /* RAW_AMBIENT  */
    {AMBS__GL_RGBA8, AMBS__GL_RGBA, AMBS__GL_UNSIGNED_BYTE, 1, 1, 0, 1}, /* BLUR_TMP     */
    {AMBS__GL_RGBA8, AMBS__GL_RGBA, AMBS__GL_UNSIGNED_BYTE, 1, 1, 0, 1}, /* AMBIENT      */
    {AMBS__GL_R8, AMBS__GL_RED, AMBS__GL_UNSIGNED_BYTE, 1, 1, 1, 0}};    /* HALF_AMBIENT */

/* Every uniform of every program, by name: AMBS__U_<NAME> is the index,
   "u_<name>" the GLSL name. */
#define AMBS__UNIFORMS(X) \
    X(RECT, rect) X(TARGET, target) X(SPRITE, sprite) X(ORIGIN, origin) X(LAYER, layer) X(DEPTH, depth) \
    X(COUNT, count) X(OFFSET, offset) X(LEVEL_MIN, level_min) X(LEVEL_MAX, level_max) X(CUTOFF_Q, cutoff_q) X(SPACING, spacing) \
    X(THRESHOLD, threshold) X(CUTOFF, cutoff) X(DEPTH_SCALE, depth_scale) X(TAP_WEIGHT, tap_weight) \
    X(INTERLEAVE, interleave) X(PATTERN, pattern) X(SRC, src) X(DIR, dir) X(RADIUS, radius) \
    X(WEIGHT, weight) X(AWARE, aware) X(TOLERANCE, tolerance) X(COLOUR, colour) X(AMBIENT, ambient) X(VIEW, view) \
    X(WINDOW, window) X(WINDOW_SCALE, window_scale) X(WINDOW_TAP, window_tap) \
    X(STRENGTH, strength) X(TINT, tint) X(GREY, grey) X(HALF, half) X(LEVELS, levels) X(LAYERED, layered) \
    X(LAYER_COUNT, layer_count) X(LAYERS, layers) X(CELL, cell) X(FLIP, flip) X(OFFSET_UV, offset_uv) \
    X(LAYER_PATTERN, layer_pattern) X(LAYER_DEPTH, layer_depth) X(LAYER_ORIGINS, layer_origins) \
    X(SIZE, size) X(PACKED, packed)
#define AMBS__U_ENUM(NAME, name) AMBS__U_##NAME,
enum { AMBS__UNIFORMS(AMBS__U_ENUM) AMBS__U_NAMES };
#undef AMBS__U_ENUM
#define AMBS__U_STRING(NAME, name) "u_" #name,
static const char *const ambs__uniform_names[AMBS__U_NAMES] = {AMBS__UNIFORMS(AMBS__U_STRING)};
#undef AMBS__U_STRING

/* A specialised program: a plan's structure compiled in (taps a pixel,
   interleave, half resolution, a layer table; a blur's radius and
   depth-awareness), its values uniforms (ambs__gl_special_for). 16 of them:
   the named levels' structures are compiled at ambs_gl_create, and a
   game's few other structures (ambs_gl_prepare) fit beside them. A blur's
   is two programs, its direction compiled in too: a software rasteriser
   runs both sides of a branch on a uniform (llvmpipe: 21 -> 12 ms, both
   passes at 1080p), as it runs both of a select. */
enum { AMBS__GL_SPECIAL = 16 };
typedef struct ambs__gl_special {
    unsigned int program[2];     /* the ambient's; a blur's along rows, then down columns */
    int is_blur;                 /* which plan below is the key            */
    int exact;                   /* a prepared plan's: its values compiled in */
    int failed;                  /* its compile failed: no programs, and the
                                    key kept so that it is not tried again
                                    each frame (the uniform program serves) */
    int uniform[2][AMBS__U_NAMES]; /* -1 where the program has none        */
    unsigned long used;
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
} ambs__gl_special;

/* The screen-sized set: resize makes a new one beside the one in use. */
typedef struct ambs__gl_targets {
    int width, height;
    unsigned int texture[AMBS_GL_TEXTURE_COUNT];
    unsigned int fbo[AMBS_GL_TEXTURE_COUNT]; /* each texture alone          */
    unsigned int fbo_sprites;                /* COLOUR + DEPTH, the sprites */
    unsigned int window, fbo_window;         /* the 8-bit ambient's view of
                                                the depth: RGBA8, W + 3 texels
                                                a row (AMBS_GL_FS_DEPTH_WINDOW),
                                                made on first use   */
    int window_failed;                       /* none can be made    */
    unsigned int depth4, fbo_depth4;         /* the depth-aware blur's:
                                                the 8-bit depth 4 pixels a
                                                texel, as the maps it blurs */
    unsigned char *scratch;                  /* W x H RGBA for copies       */
} ambs__gl_targets;

struct ambs_gl {
    ambs__gl_table gl;
    unsigned int program[AMBS__PROG_COUNT];
    int uniform[AMBS__PROG_COUNT][AMBS__U_NAMES]; /* -1 where a program lacks it */
    unsigned int vao;
    int caller_resets_state;                 /* ambs_gl_desc's: no save/restore */
    int desktop;                             /* desktop GL, not GLES: more state */
    unsigned int sampler;                    /* NEAREST, CLAMP_TO_EDGE: on
                                                units 0..2 during our passes */
    ambs__gl_targets t;                      /* 0 sizes before ambs_gl_resize */
    int max_size;                            /* GL_MAX_TEXTURE_SIZE         */
    ambs_ambient_plan default_ambient;       /* what NULL plans mean        */
    ambs_blur_plan default_blur;
    char version[64];                        /* the #version line in use    */
    ambs__gl_special special[AMBS__GL_SPECIAL];
    unsigned long clock;                     /* for least recently used     */
    unsigned int levels;                     /* R8 256 x 1: the last layer
                                                table's level_of (0: none yet) */
    unsigned char levels_held[256];
    int warming;                             /* draws one pixel a pass (ambs__gl_warm) */
    /* the caller's state per draw buffer and per viewport (ambs__gl_indexed):
       how many of each are saved, 0 where the version lacks the calls */
    int draw_buffers, blend_buffers, viewports;
};

/* The caller's state that a helper may change, saved on entry. */
enum { AMBS__GL_BUFFERS = 8, AMBS__GL_VIEWPORTS = 16 }; /* saved at most */
typedef struct ambs__gl_state {
    int program, draw_fbo, read_fbo, viewport[4], active, texture[3], sampler[3];
    int vao, array_buffer, unpack_buffer, pack_buffer, unpack[6], pack[4];
    int blend_func[4], blend_eq[2];
    unsigned char enabled[7], mask[4];
    int swap_lsb[4], polygon_mode[2]; /* desktop GL */
    unsigned char logic_op;
    /* each draw buffer's colour mask, blending and its functions; each
       viewport and its scissor test */
    unsigned char buffer_mask[AMBS__GL_BUFFERS][4], buffer_blend[AMBS__GL_BUFFERS];
    int buffer_func[AMBS__GL_BUFFERS][4], buffer_eq[AMBS__GL_BUFFERS][2];
    float viewport_at[AMBS__GL_VIEWPORTS][4];
    unsigned char scissor_at[AMBS__GL_VIEWPORTS];
} ambs__gl_state;

static const unsigned int ambs__gl_caps[7] = {
    AMBS__GL_BLEND, AMBS__GL_DEPTH_TEST, AMBS__GL_SCISSOR_TEST, AMBS__GL_STENCIL_TEST,
    AMBS__GL_CULL_FACE, AMBS__GL_DITHER, AMBS__GL_RASTERIZER_DISCARD};
static const unsigned int ambs__gl_unpack[6] = {
    AMBS__GL_UNPACK_ALIGNMENT, AMBS__GL_UNPACK_ROW_LENGTH, AMBS__GL_UNPACK_SKIP_ROWS,
    AMBS__GL_UNPACK_SKIP_PIXELS, AMBS__GL_IMAGE_HEIGHT, AMBS__GL_SKIP_IMAGES};
static const unsigned int ambs__gl_pack[4] = {
    AMBS__GL_PACK_ALIGNMENT, AMBS__GL_PACK_ROW_LENGTH, AMBS__GL_PACK_SKIP_ROWS,
    AMBS__GL_PACK_SKIP_PIXELS};
/* Desktop GL's pixel-store switches that reorder bytes or bits. */
static const unsigned int ambs__gl_swap_lsb[4] = {
    AMBS__GL_UNPACK_SWAP_BYTES, AMBS__GL_UNPACK_LSB_FIRST, AMBS__GL_PACK_SWAP_BYTES, AMBS__GL_PACK_LSB_FIRST};

/* Saves the caller's state, then sets the neutral state every pass starts
   from: no blending, tests, culling, dithering (it may change bytes) or
   discard; full colour mask; no pixel buffers; tight pixel rows; our VAO. */
static void ambs__gl_save(ambs_gl *g, ambs__gl_state *s)
{
    const ambs__gl_table *gl = &g->gl;
    int i;
    gl->GetIntegerv(AMBS__GL_CURRENT_PROGRAM, &s->program);
    gl->GetIntegerv(AMBS__GL_DRAW_FRAMEBUFFER_BINDING, &s->draw_fbo);
    gl->GetIntegerv(AMBS__GL_READ_FRAMEBUFFER_BINDING, &s->read_fbo);
    gl->GetIntegerv(AMBS__GL_VIEWPORT, s->viewport);
    gl->GetIntegerv(AMBS__GL_ACTIVE_TEXTURE, &s->active);
    for (i = 0; i < 3; ++i) {
        gl->ActiveTexture((unsigned int)(AMBS__GL_TEXTURE0 + i));
        gl->GetIntegerv(AMBS__GL_TEXTURE_BINDING_2D, &s->texture[i]);
        gl->GetIntegerv(AMBS__GL_SAMPLER_BINDING, &s->sampler[i]);
    }
    gl->GetIntegerv(AMBS__GL_VERTEX_ARRAY_BINDING, &s->vao);
    gl->GetIntegerv(AMBS__GL_ARRAY_BUFFER_BINDING, &s->array_buffer);
    gl->GetIntegerv(AMBS__GL_PIXEL_UNPACK_BUFFER_BINDING, &s->unpack_buffer);
    gl->GetIntegerv(AMBS__GL_PIXEL_PACK_BUFFER_BINDING, &s->pack_buffer);
    for (i = 0; i < 6; ++i) gl->GetIntegerv(ambs__gl_unpack[i], &s->unpack[i]);
    for (i = 0; i < 4; ++i) gl->GetIntegerv(ambs__gl_pack[i], &s->pack[i]);
    gl->GetIntegerv(AMBS__GL_BLEND_SRC_RGB, &s->blend_func[0]);
    gl->GetIntegerv(AMBS__GL_BLEND_DST_RGB, &s->blend_func[1]);
    gl->GetIntegerv(AMBS__GL_BLEND_SRC_ALPHA, &s->blend_func[2]);
    gl->GetIntegerv(AMBS__GL_BLEND_DST_ALPHA, &s->blend_func[3]);
    gl->GetIntegerv(AMBS__GL_BLEND_EQUATION_RGB, &s->blend_eq[0]);
    gl->GetIntegerv(AMBS__GL_BLEND_EQUATION_ALPHA, &s->blend_eq[1]);
    gl->GetBooleanv(AMBS__GL_COLOR_WRITEMASK, s->mask);
    for (i = 0; i < 7; ++i) s->enabled[i] = gl->IsEnabled(ambs__gl_caps[i]);
    for (i = 1; i < g->draw_buffers; ++i) { /* (the first: the calls above) */
        gl->GetBooleani_v(AMBS__GL_COLOR_WRITEMASK, (unsigned int)i, s->buffer_mask[i]);
        s->buffer_blend[i] = gl->IsEnabledi(AMBS__GL_BLEND, (unsigned int)i);
    }
    for (i = 1; i < g->blend_buffers; ++i) {
        gl->GetIntegeri_v(AMBS__GL_BLEND_SRC_RGB, (unsigned int)i, &s->buffer_func[i][0]);
        gl->GetIntegeri_v(AMBS__GL_BLEND_DST_RGB, (unsigned int)i, &s->buffer_func[i][1]);
        gl->GetIntegeri_v(AMBS__GL_BLEND_SRC_ALPHA, (unsigned int)i, &s->buffer_func[i][2]);
        gl->GetIntegeri_v(AMBS__GL_BLEND_DST_ALPHA, (unsigned int)i, &s->buffer_func[i][3]);
        gl->GetIntegeri_v(AMBS__GL_BLEND_EQUATION_RGB, (unsigned int)i, &s->buffer_eq[i][0]);
        gl->GetIntegeri_v(AMBS__GL_BLEND_EQUATION_ALPHA, (unsigned int)i, &s->buffer_eq[i][1]);
    }
    for (i = 1; i < g->viewports; ++i) {
        gl->GetFloati_v(AMBS__GL_VIEWPORT, (unsigned int)i, s->viewport_at[i]);
        s->scissor_at[i] = gl->IsEnabledi(AMBS__GL_SCISSOR_TEST, (unsigned int)i);
    }
    if (g->desktop) {
        for (i = 0; i < 4; ++i) gl->GetIntegerv(ambs__gl_swap_lsb[i], &s->swap_lsb[i]);
        s->logic_op = gl->IsEnabled(AMBS__GL_COLOR_LOGIC_OP);
        if (gl->PolygonMode) gl->GetIntegerv(AMBS__GL_POLYGON_MODE, s->polygon_mode);
    }
}

/* The state the passes need; saved first unless the caller resets state
   itself (ambs_gl_desc.caller_resets_state). */
static void ambs__gl_begin(ambs_gl *g, ambs__gl_state *s)
{
    const ambs__gl_table *gl = &g->gl;
    int i;
    if (!g->caller_resets_state) ambs__gl_save(g, s);
    for (i = 0; i < 3; ++i) gl->BindSampler((unsigned int)i, g->sampler);
    for (i = 0; i < 7; ++i) gl->Disable(ambs__gl_caps[i]);
    gl->ColorMask(1, 1, 1, 1);
    gl->BindBuffer(AMBS__GL_PIXEL_UNPACK_BUFFER, 0);
    gl->BindBuffer(AMBS__GL_PIXEL_PACK_BUFFER, 0);
    for (i = 0; i < 6; ++i) gl->PixelStorei(ambs__gl_unpack[i], i == 0 ? 1 : 0);
    for (i = 0; i < 4; ++i) gl->PixelStorei(ambs__gl_pack[i], i == 0 ? 1 : 0);
    if (g->desktop) { /* byte order, logic ops and line or point polygons change every pass */
        for (i = 0; i < 4; ++i) gl->PixelStorei(ambs__gl_swap_lsb[i], 0);
        gl->Disable(AMBS__GL_COLOR_LOGIC_OP);
        if (gl->PolygonMode) gl->PolygonMode(AMBS__GL_FRONT_AND_BACK, AMBS__GL_FILL);
    }
    gl->BindVertexArray(g->vao);
}

/* Restores what ambs__gl_begin saved. A name the caller deleted while it
   was bound (a program is only really deleted once it stops being current)
   is not rebound: binding it again would be an error. */
static void ambs__gl_end(ambs_gl *g, const ambs__gl_state *s)
{
    const ambs__gl_table *gl = &g->gl;
    int i;
    if (g->caller_resets_state) return;
    gl->UseProgram(s->program && gl->IsProgram((unsigned int)s->program) ? (unsigned int)s->program : 0);
    gl->BindFramebuffer(AMBS__GL_DRAW_FRAMEBUFFER,
                        s->draw_fbo && gl->IsFramebuffer((unsigned int)s->draw_fbo) ? (unsigned int)s->draw_fbo : 0);
    gl->BindFramebuffer(AMBS__GL_READ_FRAMEBUFFER,
                        s->read_fbo && gl->IsFramebuffer((unsigned int)s->read_fbo) ? (unsigned int)s->read_fbo : 0);
    gl->Viewport(s->viewport[0], s->viewport[1], s->viewport[2], s->viewport[3]);
    for (i = 0; i < 3; ++i) {
        unsigned int t = (unsigned int)s->texture[i], smp = (unsigned int)s->sampler[i];
        gl->ActiveTexture((unsigned int)(AMBS__GL_TEXTURE0 + i));
        gl->BindTexture(AMBS__GL_TEXTURE_2D, t && gl->IsTexture(t) ? t : 0);
        gl->BindSampler((unsigned int)i, smp && gl->IsSampler(smp) ? smp : 0);
    }
    gl->ActiveTexture((unsigned int)s->active);
    gl->BindVertexArray(s->vao && gl->IsVertexArray((unsigned int)s->vao) ? (unsigned int)s->vao : 0);
    gl->BindBuffer(AMBS__GL_ARRAY_BUFFER, s->array_buffer && gl->IsBuffer((unsigned int)s->array_buffer) ? (unsigned int)s->array_buffer : 0);
    gl->BindBuffer(AMBS__GL_PIXEL_UNPACK_BUFFER, s->unpack_buffer && gl->IsBuffer((unsigned int)s->unpack_buffer) ? (unsigned int)s->unpack_buffer : 0);
    gl->BindBuffer(AMBS__GL_PIXEL_PACK_BUFFER, s->pack_buffer && gl->IsBuffer((unsigned int)s->pack_buffer) ? (unsigned int)s->pack_buffer : 0);
    for (i = 0; i < 6; ++i) gl->PixelStorei(ambs__gl_unpack[i], s->unpack[i]);
    for (i = 0; i < 4; ++i) gl->PixelStorei(ambs__gl_pack[i], s->pack[i]);
    gl->BlendFuncSeparate((unsigned int)s->blend_func[0], (unsigned int)s->blend_func[1],
                          (unsigned int)s->blend_func[2], (unsigned int)s->blend_func[3]);
    gl->BlendEquationSeparate((unsigned int)s->blend_eq[0], (unsigned int)s->blend_eq[1]);
    gl->ColorMask(s->mask[0], s->mask[1], s->mask[2], s->mask[3]);
    for (i = 0; i < 7; ++i) {
        if (s->enabled[i]) gl->Enable(ambs__gl_caps[i]);
        else gl->Disable(ambs__gl_caps[i]);
    }
    /* the calls above set every buffer and viewport as the first: each its own again */
    for (i = 1; i < g->draw_buffers; ++i) {
        const unsigned char *m = s->buffer_mask[i];
        gl->ColorMaski((unsigned int)i, m[0], m[1], m[2], m[3]);
        if (s->buffer_blend[i]) gl->Enablei(AMBS__GL_BLEND, (unsigned int)i);
        else gl->Disablei(AMBS__GL_BLEND, (unsigned int)i);
    }
    for (i = 1; i < g->blend_buffers; ++i) {
        const int *f = s->buffer_func[i];
        gl->BlendFuncSeparatei((unsigned int)i, (unsigned int)f[0], (unsigned int)f[1], (unsigned int)f[2],
                               (unsigned int)f[3]);
        gl->BlendEquationSeparatei((unsigned int)i, (unsigned int)s->buffer_eq[i][0], (unsigned int)s->buffer_eq[i][1]);
    }
    for (i = 1; i < g->viewports; ++i) {
        const float *v = s->viewport_at[i];
        gl->ViewportIndexedf((unsigned int)i, v[0], v[1], v[2], v[3]);
        if (s->scissor_at[i]) gl->Enablei(AMBS__GL_SCISSOR_TEST, (unsigned int)i);
        else gl->Disablei(AMBS__GL_SCISSOR_TEST, (unsigned int)i);
    }
    if (g->desktop) {
        for (i = 0; i < 4; ++i) gl->PixelStorei(ambs__gl_swap_lsb[i], s->swap_lsb[i]);
        if (s->logic_op) gl->Enable(AMBS__GL_COLOR_LOGIC_OP);
        /* a core profile keeps one mode for both faces */
        if (gl->PolygonMode) gl->PolygonMode(AMBS__GL_FRONT_AND_BACK, (unsigned int)s->polygon_mode[0]);
    }
}

static ambs_result ambs__gl_load(ambs__gl_table *t, ambs_gl_loader get)
{
#ifdef AMBSHADOW_GL_DIRECT
#define AMBS__GL_DIRECT(ret, name, args) t->name = gl##name;
    AMBS__GL_FUNCTIONS(AMBS__GL_DIRECT)
#ifdef GL_POLYGON_MODE /* desktop GL headers: glPolygonMode is declared */
    AMBS__GL_DESKTOP_FUNCTIONS(AMBS__GL_DIRECT)
#else
    t->PolygonMode = NULL;
#endif
#undef AMBS__GL_DIRECT
    /* (the caller's headers may not declare them: not used) */
#define AMBS__GL_DIRECT_NONE(ret, name, args) t->name = NULL;
    AMBS__GL_INDEXED_FUNCTIONS(AMBS__GL_DIRECT_NONE)
#undef AMBS__GL_DIRECT_NONE
    (void)get;
    return AMBS_OK;
#else
    /* A function pointer cast between two function pointer types is valid
       C; the loader returns the address as a generic one. */
#define AMBS__GL_GET(ret, name, args)                                   \
    t->name = (ret (AMBS__APIENTRY *) args)get("gl" #name);             \
    if (!t->name) return AMBS_ERR_GL_LOAD;
    if (!get) return AMBS_ERR_NULL_POINTER;
    AMBS__GL_FUNCTIONS(AMBS__GL_GET)
#undef AMBS__GL_GET
#define AMBS__GL_GET_DESKTOP(ret, name, args) t->name = (ret (AMBS__APIENTRY *) args)get("gl" #name);
    AMBS__GL_DESKTOP_FUNCTIONS(AMBS__GL_GET_DESKTOP)
    AMBS__GL_INDEXED_FUNCTIONS(AMBS__GL_GET_DESKTOP)
#undef AMBS__GL_GET_DESKTOP
    return AMBS_OK;
#endif
}

static void ambs__gl_log(char *log, int log_size, const char *version, const char *what,
                         const char *detail)
{
    size_t n;
    if (!log || log_size <= 0) return;
    n = (size_t)log_size;
    log[0] = 0;
    strncat(log, what, n - 1);
    strncat(log, " (", n - 1 - strlen(log));
    strncat(log, version, n - 1 - strlen(log));
    strncat(log, "):\n", n - 1 - strlen(log));
    strncat(log, detail, n - 1 - strlen(log));
}

/* Compiles one shader; on failure writes its log (with the version) and
   returns 0. */
static unsigned int ambs__gl_shader(ambs_gl *g, ambs_gl_shader_id id, const char *version,
                                    const char *defines, char *log, int log_size)
{
    const ambs__gl_table *gl = &g->gl;
    char text[16384], info[2048];
    const char *src = text;
    int ok = 0, len;
    unsigned int sh;
    len = ambs__gl_shader_text(id, version, defines, text, (int)sizeof text);
    AMBSHADOW_ASSERT(len > 0 && len < (int)sizeof text);
    if (len <= 0 || len >= (int)sizeof text) return 0; /* (without asserts: a failed compile, not a read past text) */
    sh = gl->CreateShader(id <= AMBS_GL_VS_SPRITE ? AMBS__GL_VERTEX_SHADER : AMBS__GL_FRAGMENT_SHADER);
    gl->ShaderSource(sh, 1, &src, &len);
    gl->CompileShader(sh);
    gl->GetShaderiv(sh, AMBS__GL_COMPILE_STATUS, &ok);
    if (!ok) {
        info[0] = 0;
        gl->GetShaderInfoLog(sh, (int)sizeof info, NULL, info);
        ambs__gl_log(log, log_size, version, "ambshadow: shader compile failed", info);
        gl->DeleteShader(sh);
        return 0;
    }
    return sh;
}

/* Compiles and links a vertex and fragment shader (defines before each
   one's text) into *out. */
static ambs_result ambs__gl_link(ambs_gl *g, ambs_gl_shader_id vs_id, ambs_gl_shader_id fs_id,
                                 const char *version, const char *defines, char *log, int log_size,
                                 unsigned int *out)
{
    const ambs__gl_table *gl = &g->gl;
    unsigned int vs = ambs__gl_shader(g, vs_id, version, defines, log, log_size), fs, p;
    int ok = 0;
    if (!vs) return AMBS_ERR_GL_COMPILE;
    fs = ambs__gl_shader(g, fs_id, version, defines, log, log_size);
    if (!fs) {
        gl->DeleteShader(vs);
        return AMBS_ERR_GL_COMPILE;
    }
    p = gl->CreateProgram();
    gl->AttachShader(p, vs);
    gl->AttachShader(p, fs);
    gl->LinkProgram(p);
    gl->DeleteShader(vs); /* flagged: freed with the program */
    gl->DeleteShader(fs);
    gl->GetProgramiv(p, AMBS__GL_LINK_STATUS, &ok);
    if (!ok) {
        char info[2048];
        info[0] = 0;
        gl->GetProgramInfoLog(p, (int)sizeof info, NULL, info);
        ambs__gl_log(log, log_size, version, "ambshadow: program link failed", info);
        gl->DeleteProgram(p);
        return AMBS_ERR_GL_LINK;
    }
    *out = p;
    return AMBS_OK;
}

static ambs_result ambs__gl_program(ambs_gl *g, int prog, ambs_gl_shader_id vs_id,
                                    ambs_gl_shader_id fs_id, const char *defines, const char *version, char *log,
                                    int log_size)
{
    unsigned int p;
    int u;
    ambs_result r = ambs__gl_link(g, vs_id, fs_id, version, defines, log, log_size, &p);
    if (r != AMBS_OK) return r;
    g->program[prog] = p;
    for (u = 0; u < AMBS__U_NAMES; ++u)
        g->uniform[prog][u] = g->gl.GetUniformLocation(p, ambs__uniform_names[u]);
    return AMBS_OK;
}

/* The 8-bit ambient program with a plan's constants compiled in, kept in
   a small cache (least recently used out): a frame's plan is usually the
   last frame's, and the compile happens on its first use only. */
/* A plan as #defines for AMBS_GL_FS_AMBIENT_U8: its structure, and for a
   prepared plan its values too (GL rows run bottom-up: a screen offset dy
   is -dy in texels). */
static void ambs__gl_plan_defines(const ambs_ambient_plan *plan, int exact, char *buf, size_t size)
{
    size_t n = 0;
    int i, taps = plan->count * (plan->interleave ? 4 : 1);
    n += (size_t)snprintf(buf, size,
                          "#define AMBS_N %d\n#define AMBS_DIV_N(x) ((x) / %d)\n#define AMBS_IL %s\n#define AMBS_HALF %s\n"
                          "#define AMBS_LAYERED %s\n",
                          plan->count, plan->count, plan->interleave ? "true" : "false",
                          plan->half_resolution ? "true" : "false", plan->layer_count ? "true" : "false");
    /* one subset read at full size without a table: 4 pixels a tap from
       the depth window; live offsets of at most 16 taps there as varyings
       (8 vectors; GLSL ES promises 15) */
    if (!plan->interleave && !plan->half_resolution && !plan->layer_count && n < size) {
        n += (size_t)snprintf(buf + n, size - n, "#define AMBS_WINDOW\n");
        if (!exact && plan->count <= 16 && n < size)
            n += (size_t)snprintf(buf + n, size - n, "#define AMBS_VTAPS %d\n", (plan->count + 1) / 2);
    }
    if (!exact || n >= size) return;
    n += (size_t)snprintf(buf + n, size - n, "const ivec2 ambs_off[%d] = ivec2[%d](", taps, taps);
    for (i = 0; i < taps && n < size; ++i)
        n += (size_t)snprintf(buf + n, size - n, "%sivec2(%d, %d)", i ? ", " : "", plan->dx[i], -plan->dy[i]);
    if (n < size)
        snprintf(buf + n, size - n,
                 ");\n#define AMBS_OFF(i) ambs_off[i]\n#define AMBS_TAP_UV(i) (vec2(ambs_off[i]) * inv)\n"
                 "#define AMBS_LMIN %d\n#define AMBS_LMAX %d\n#define AMBS_CUTOFF_Q %d\n#define AMBS_SPACING %d\n"
                 "#define AMBS_DIV_S(x) ((x) / %d)\n",
                 plan->level_min, plan->level_max, plan->cutoff_q, plan->layer_spacing, plan->layer_spacing);
}

/* Whether a program made for plan a serves plan b: the same structure;
   for a prepared (exact) program, the same values too. */
static int ambs__same_plan(const ambs_ambient_plan *a, const ambs_ambient_plan *b, int exact)
{
    int i;
    if (a->count != b->count || a->interleave != b->interleave || a->half_resolution != b->half_resolution ||
        (a->layer_count != 0) != (b->layer_count != 0))
        return 0;
    if (!exact) return 1;
    if (a->level_min != b->level_min || a->level_max != b->level_max || a->cutoff_q != b->cutoff_q ||
        a->layer_spacing != b->layer_spacing)
        return 0;
    for (i = 0; i < a->count * (a->interleave ? 4 : 1); ++i)
        if (a->dx[i] != b->dx[i] || a->dy[i] != b->dy[i]) return 0;
    return 1;
}

static int ambs__same_blur(const ambs_blur_plan *a, const ambs_blur_plan *b, int exact)
{
    int k;
    if (a->radius != b->radius || (a->depth_aware != 0) != (b->depth_aware != 0)) return 0;
    if (!exact) return 1;
    if (a->tolerance_levels != b->tolerance_levels) return 0;
    for (k = 0; k <= 2 * a->radius; ++k)
        if (a->weight[k] != b->weight[k]) return 0;
    return 1;
}

static void ambs__gl_blur_defines(const ambs_blur_plan *plan, int exact, char *buf, size_t size)
{
    size_t n = 0;
    int k, taps = 2 * plan->radius + 1;
    n += (size_t)snprintf(buf, size, "#define AMBS_R %d\n#define AMBS_AWARE %s\n", plan->radius,
                          plan->depth_aware ? "true" : "false");
    if (!exact || n >= size) return;
    n += (size_t)snprintf(buf + n, size - n, "const float ambs_w[%d] = float[%d](", taps, taps);
    for (k = 0; k < taps && n < size; ++k) n += (size_t)snprintf(buf + n, size - n, "%s%d.0", k ? ", " : "", plan->weight[k]);
    if (n < size)
        snprintf(buf + n, size - n, ");\n#define AMBS_W(k) ambs_w[k]\n#define AMBS_TOL %d\n", plan->tolerance_levels);
}

static void ambs__gl_special_free(ambs_gl *g, ambs__gl_special *c)
{
    if (c->program[0]) g->gl.DeleteProgram(c->program[0]);
    if (c->program[1]) g->gl.DeleteProgram(c->program[1]);
    memset(c, 0, sizeof *c);
}

/* The cached program for an ambient plan (blur NULL) or a blur plan: a
   prepared plan's own (values compiled in) where there is one, else its
   structure's, compiled now if need be (exact: make the prepared one).
   NULL where a compile failed, now or before (a driver that fails once
   fails again: remembered, not compiled each frame): the uniform program
   serves. */
static ambs__gl_special *ambs__gl_special_find(ambs_gl *g, const ambs_ambient_plan *plan,
                                               const ambs_blur_plan *blur, int exact)
{
    ambs__gl_special *found = NULL;
    int i;
    for (i = 0; i < AMBS__GL_SPECIAL; ++i) {
        ambs__gl_special *c = &g->special[i];
        if ((!c->program[0] && !c->failed) || c->is_blur != (blur != NULL) || (exact && !c->exact) ||
            (c->failed && c->exact != exact)) /* a failed one answers for its own kind only */
            continue;
        if (blur ? ambs__same_blur(&c->blur, blur, c->exact) : ambs__same_plan(&c->plan, plan, c->exact))
            if (!found || found->failed > c->failed || (found->failed == c->failed && c->exact > found->exact))
                found = c; /* one that compiled first, then a prepared plan's own */
    }
    return found;
}

/* Whether the cache holds a program that compiled for this structure */
static int ambs__gl_special_held(ambs_gl *g, const ambs_ambient_plan *plan, const ambs_blur_plan *blur)
{
    const ambs__gl_special *found = ambs__gl_special_find(g, plan, blur, 0);
    return found && !found->failed;
}

static const ambs__gl_special *ambs__gl_special_for(ambs_gl *g, const ambs_ambient_plan *plan,
                                                    const ambs_blur_plan *blur, int exact)
{
    char defines[4096];
    ambs__gl_special *slot = NULL, *found = ambs__gl_special_find(g, plan, blur, exact);
    int i, dir;
    if (found) {
        found->used = ++g->clock;
        return found->failed ? NULL : found;
    }
    for (i = 0; i < AMBS__GL_SPECIAL; ++i) { /* an empty slot, else the least recently used */
        ambs__gl_special *c = &g->special[i];
        if (!c->program[0] && !c->failed) {
            slot = c;
            break;
        }
        if (!slot || c->used < slot->used) slot = c;
    }
    ambs__gl_special_free(g, slot);
    for (dir = 0; dir < (blur ? 2 : 1); ++dir) {
        size_t n;
        if (blur) ambs__gl_blur_defines(blur, exact, defines, sizeof defines);
        else ambs__gl_plan_defines(plan, exact, defines, sizeof defines);
        n = strlen(defines);
        if (blur) snprintf(defines + n, sizeof defines - n, "#define AMBS_ALONG_ROWS %s\n", dir ? "false" : "true");
        if (ambs__gl_link(g, AMBS_GL_VS_FULLSCREEN, blur ? AMBS_GL_FS_BLUR : AMBS_GL_FS_AMBIENT_U8, g->version,
                          defines, NULL, 0, &slot->program[dir]) != AMBS_OK) {
            ambs__gl_special_free(g, slot);
            slot->failed = 1;
            break;
        }
        for (i = 0; i < AMBS__U_NAMES; ++i)
            slot->uniform[dir][i] = g->gl.GetUniformLocation(slot->program[dir], ambs__uniform_names[i]);
    }
    slot->is_blur = blur != NULL;
    slot->exact = exact;
    if (blur) slot->blur = *blur;
    else slot->plan = *plan;
    slot->used = ++g->clock;
    return slot->failed ? NULL : slot;
}

static void ambs__gl_delete_targets(const ambs__gl_table *gl, ambs__gl_targets *t)
{
    gl->DeleteFramebuffers(AMBS_GL_TEXTURE_COUNT, t->fbo); /* 0 names are ignored */
    gl->DeleteFramebuffers(1, &t->fbo_sprites);
    gl->DeleteFramebuffers(1, &t->fbo_window);
    gl->DeleteFramebuffers(1, &t->fbo_depth4);
    gl->DeleteTextures(AMBS_GL_TEXTURE_COUNT, t->texture);
    gl->DeleteTextures(1, &t->window);
    gl->DeleteTextures(1, &t->depth4);
    AMBSHADOW_FREE(t->scratch);
}

static void ambs__gl_free_targets(ambs_gl *g)
{
    ambs__gl_delete_targets(&g->gl, &g->t);
    memset(&g->t, 0, sizeof g->t);
}

AMBSHADOW_DEF void ambs_gl_destroy(ambs_gl *gl)
{
    int i;
    if (!gl) return;
    ambs__gl_free_targets(gl);
    for (i = 0; i < AMBS__PROG_COUNT; ++i)
        if (gl->program[i]) gl->gl.DeleteProgram(gl->program[i]);
    for (i = 0; i < AMBS__GL_SPECIAL; ++i)
        ambs__gl_special_free(gl, &gl->special[i]);
    if (gl->vao) gl->gl.DeleteVertexArrays(1, &gl->vao);
    if (gl->levels) gl->gl.DeleteTextures(1, &gl->levels);
    if (gl->sampler) gl->gl.DeleteSamplers(1, &gl->sampler);
    AMBSHADOW_FREE(gl);
}

static void ambs__gl_warm(ambs_gl *g, const ambs_ambient_plan *ambient, const ambs_blur_plan *blur);

/* The structures of the named levels (at the default sigma, each its own
   blur: ambs_quality_apply sets depth_aware): compiled once
   (ambs_gl_create), so a level's first frame compiles nothing, and drawn
   once at each size (ambs_gl_resize, ambs__gl_warm), so that it finishes
   nothing either. A failure here leaves the uniform programs to serve. */
static void ambs__gl_levels(ambs_gl *g, int draw)
{
    int q;
    for (q = 0; q < AMBS_QUALITY_COUNT; ++q) {
        ambs_ambient_params ap = ambs_ambient_default();
        ambs_blur_params bp = ambs_blur_default();
        ambs_ambient_plan plan;
        ambs_blur_plan blur;
        if (ambs_quality_apply((ambs_quality)q, &ap, &bp) != AMBS_OK || ambs_ambient_plan_init(&plan, &ap) != AMBS_OK ||
            ambs_blur_plan_init(&blur, &bp) != AMBS_OK)
            continue;
        if (draw) {
            ambs__gl_warm(g, &plan, &blur);
        } else {
            ambs__gl_special_for(g, &plan, NULL, 0);
            ambs__gl_special_for(g, NULL, &blur, 0);
        }
    }
}

/* GL_VERSION's number times 10 (desktop "4.6.0 NVIDIA ...", GLES "OpenGL
   ES 3.2 ..."), 0 where it has none */
static int ambs__gl_version10(const char *version)
{
    const char *at = version ? strstr(version, "OpenGL ES ") : NULL;
    int major = 0, minor = 0;
    if (!version || sscanf(at ? at + 10 : version, "%d.%d", &major, &minor) != 2 || major < 0 || major > 99 ||
        minor < 0 || minor > 9)
        return 0;
    return 10 * major + minor;
}

/* How many draw buffers and viewports the state save holds one by one,
   from the version (version: GL_VERSION): draw buffers' masks and
   blending from GL 3.0 and GLES 3.2, their blend functions from GL 4.0
   and GLES 3.2, viewports and their scissor tests from GL 4.1; none
   where a call is missing (a caller's own loader, AMBSHADOW_GL_DIRECT). */
static void ambs__gl_indexed(ambs_gl *g, const char *version)
{
    const ambs__gl_table *gl = &g->gl;
    const int version10 = ambs__gl_version10(version);
    int n = 0;
    g->draw_buffers = g->blend_buffers = g->viewports = 0;
    if (!gl->GetBooleani_v || !gl->GetIntegeri_v || !gl->IsEnabledi || !gl->Enablei || !gl->Disablei || !gl->ColorMaski)
        return;
    if (g->desktop ? version10 >= 30 : version10 >= 32) {
        gl->GetIntegerv(AMBS__GL_MAX_DRAW_BUFFERS, &n);
        g->draw_buffers = n < 0 ? 0 : n > AMBS__GL_BUFFERS ? AMBS__GL_BUFFERS : n;
    }
    if ((g->desktop ? version10 >= 40 : version10 >= 32) && gl->BlendFuncSeparatei && gl->BlendEquationSeparatei)
        g->blend_buffers = g->draw_buffers;
    if (g->desktop && version10 >= 41 && gl->GetFloati_v && gl->ViewportIndexedf) {
        n = 0;
        gl->GetIntegerv(AMBS__GL_MAX_VIEWPORTS, &n);
        g->viewports = n < 0 ? 0 : n > AMBS__GL_VIEWPORTS ? AMBS__GL_VIEWPORTS : n;
    }
}

AMBSHADOW_DEF ambs_result ambs_gl_create(ambs_gl **out, const ambs_gl_desc *desc, char *log,
                                         int log_size)
{
#define AMBS__PROG_SHADERS(name, vs, fs, defines) {vs, fs, defines},
    static const struct { ambs_gl_shader_id vs, fs; const char *defines; } programs[AMBS__PROG_COUNT] = {
        AMBS__PROGRAMS(AMBS__PROG_SHADERS)};
#undef AMBS__PROG_SHADERS
    ambs_gl *g;
    ambs_result r;
    const char *version;
    int i;
    if (log && log_size > 0) log[0] = 0;
    if (!out || !desc) return AMBS_ERR_NULL_POINTER;
    *out = NULL;
    g = (ambs_gl *)AMBSHADOW_MALLOC(sizeof *g);
    if (!g) return AMBS_ERR_OUT_OF_MEMORY;
    memset(g, 0, sizeof *g);
    if ((r = ambs__gl_load(&g->gl, desc->get_proc_address)) != AMBS_OK) {
        AMBSHADOW_FREE(g);
        return r;
    }
    {
        const char *v = (const char *)g->gl.GetString(AMBS__GL_VERSION);
        g->desktop = !v || !strstr(v, "OpenGL ES");
        ambs__gl_indexed(g, v);
    }
    version = desc->glsl_version ? desc->glsl_version : g->desktop ? "#version 330 core" : "#version 300 es";
    if (strlen(version) >= sizeof g->version) {
        AMBSHADOW_FREE(g);
        return AMBS_ERR_BAD_ARGUMENT;
    }
    strcpy(g->version, version);
    g->caller_resets_state = desc->caller_resets_state != 0;
    for (i = 0; i < AMBS__PROG_COUNT; ++i) {
        r = ambs__gl_program(g, i, programs[i].vs, programs[i].fs, programs[i].defines, version, log, log_size);
        if (r != AMBS_OK) {
            ambs_gl_destroy(g);
            return r;
        }
    }
    g->gl.GenVertexArrays(1, &g->vao);
    /* texture() at texel centres with this sampler is texelFetch with a
       free clamp, whatever the parameters of the caller's own textures */
    g->gl.GenSamplers(1, &g->sampler);
    g->gl.SamplerParameteri(g->sampler, AMBS__GL_TEXTURE_MIN_FILTER, AMBS__GL_NEAREST);
    g->gl.SamplerParameteri(g->sampler, AMBS__GL_TEXTURE_MAG_FILTER, AMBS__GL_NEAREST);
    g->gl.SamplerParameteri(g->sampler, AMBS__GL_TEXTURE_WRAP_S, AMBS__GL_CLAMP_TO_EDGE);
    g->gl.SamplerParameteri(g->sampler, AMBS__GL_TEXTURE_WRAP_T, AMBS__GL_CLAMP_TO_EDGE);
    g->gl.GetIntegerv(AMBS__GL_MAX_TEXTURE_SIZE, &g->max_size);
    ambs__ambient_or_default(NULL, &g->default_ambient);
    ambs__blur_or_default(NULL, &g->default_blur);
    ambs__gl_levels(g, 0);
    *out = g;
    return AMBS_OK;
}



/* A context texture's size: the context's, or half of it. */
static int ambs__gl_w(const ambs_gl *g, ambs_gl_texture_id id) { return ambs__gl_formats[id].half ? AMBS_HALF_SIZE(g->t.width) : g->t.width; }
/* its width in texels (a packed map's: 4 pixels a texel) */
static int ambs__gl_texels(const ambs_gl *g, ambs_gl_texture_id id)
{
    return ambs__gl_formats[id].packed ? (ambs__gl_w(g, id) + 3) / 4 : ambs__gl_w(g, id);
}
static int ambs__gl_h(const ambs_gl *g, ambs_gl_texture_id id) { return ambs__gl_formats[id].half ? AMBS_HALF_SIZE(g->t.height) : g->t.height; }

static void ambs__gl_texture(ambs_gl *g, unsigned int *texture, const ambs__gl_format *f, int w, int h)
{
    const ambs__gl_table *gl = &g->gl;
    gl->GenTextures(1, texture);
    gl->BindTexture(AMBS__GL_TEXTURE_2D, *texture);
    /* NEAREST: no mipmaps needed for completeness (texelFetch needs it). */
    gl->TexParameteri(AMBS__GL_TEXTURE_2D, AMBS__GL_TEXTURE_MIN_FILTER, AMBS__GL_NEAREST);
    gl->TexParameteri(AMBS__GL_TEXTURE_2D, AMBS__GL_TEXTURE_MAG_FILTER, AMBS__GL_NEAREST);
    gl->TexParameteri(AMBS__GL_TEXTURE_2D, AMBS__GL_TEXTURE_WRAP_S, AMBS__GL_CLAMP_TO_EDGE);
    gl->TexParameteri(AMBS__GL_TEXTURE_2D, AMBS__GL_TEXTURE_WRAP_T, AMBS__GL_CLAMP_TO_EDGE);
    gl->TexImage2D(AMBS__GL_TEXTURE_2D, 0, f->internal, w, h, 0, f->format, f->type, NULL);
}

/* The framebuffer being built is complete. */
static ambs_result ambs__gl_complete(const ambs_gl *g)
{
    g->gl.ReadBuffer(AMBS__GL_COLOR_ATTACHMENT0);
    return g->gl.CheckFramebufferStatus(AMBS__GL_FRAMEBUFFER) == AMBS__GL_FRAMEBUFFER_COMPLETE
               ? AMBS_OK : AMBS_ERR_GL_FRAMEBUFFER;
}

/* A framebuffer of one texture; complete or not. */
static ambs_result ambs__gl_framebuffer_of(ambs_gl *g, unsigned int *fbo, unsigned int texture)
{
    g->gl.GenFramebuffers(1, fbo);
    g->gl.BindFramebuffer(AMBS__GL_FRAMEBUFFER, *fbo);
    g->gl.FramebufferTexture2D(AMBS__GL_FRAMEBUFFER, AMBS__GL_COLOR_ATTACHMENT0, AMBS__GL_TEXTURE_2D, texture, 0);
    return ambs__gl_complete(g);
}

static ambs_result ambs__gl_make_targets(ambs_gl *g)
{
    static const unsigned int both[2] = {AMBS__GL_COLOR_ATTACHMENT0, AMBS__GL_COLOR_ATTACHMENT1};
    const ambs__gl_table *gl = &g->gl;
    ambs_result r;
    int i;
    for (i = 0; i < AMBS_GL_TEXTURE_COUNT; ++i)
        ambs__gl_texture(g, &g->t.texture[i], &ambs__gl_formats[i], ambs__gl_texels(g, (ambs_gl_texture_id)i),
                         ambs__gl_h(g, (ambs_gl_texture_id)i));
    for (i = 0; i < AMBS_GL_TEXTURE_COUNT; ++i)
        if (ambs__gl_formats[i].renderable && (r = ambs__gl_framebuffer_of(g, &g->t.fbo[i], g->t.texture[i])) != AMBS_OK)
            return r;
    ambs__gl_texture(g, &g->t.depth4, &ambs__gl_formats[AMBS_GL_AMBIENT], ambs__gl_texels(g, AMBS_GL_AMBIENT),
                     g->t.height);
    if ((r = ambs__gl_framebuffer_of(g, &g->t.fbo_depth4, g->t.depth4)) != AMBS_OK) return r;

    /* The sprite pass writes colour and depth in one draw. */
    gl->GenFramebuffers(1, &g->t.fbo_sprites);
    gl->BindFramebuffer(AMBS__GL_FRAMEBUFFER, g->t.fbo_sprites);
    gl->FramebufferTexture2D(AMBS__GL_FRAMEBUFFER, AMBS__GL_COLOR_ATTACHMENT0, AMBS__GL_TEXTURE_2D,
                             g->t.texture[AMBS_GL_COLOUR], 0);
    gl->FramebufferTexture2D(AMBS__GL_FRAMEBUFFER, AMBS__GL_COLOR_ATTACHMENT1, AMBS__GL_TEXTURE_2D,
                             g->t.texture[AMBS_GL_DEPTH], 0);
    gl->DrawBuffers(2, both);
    return ambs__gl_complete(g);
}

AMBSHADOW_DEF ambs_result ambs_gl_resize(ambs_gl *gl, int width, int height)
{
    ambs__gl_state s;
    ambs__gl_targets old;
    ambs_result r;
    if (!gl) return AMBS_ERR_NULL_POINTER;
    /* Checked before any GL call: a texture above the driver's limit would
       leave GL errors and an incomplete framebuffer behind. */
    if (width <= 0 || height <= 0 || width > AMBSHADOW_MAX_DIMENSION || height > AMBSHADOW_MAX_DIMENSION ||
        width > gl->max_size || height > gl->max_size)
        return AMBS_ERR_BAD_SIZE;
    /* The new set is made beside the one in use, which goes only once the
       new one is complete: on any error the context is as it was. */
    old = gl->t;
    memset(&gl->t, 0, sizeof gl->t);
    gl->t.scratch = (unsigned char *)AMBSHADOW_MALLOC((size_t)width * (size_t)height * 4);
    if (!gl->t.scratch) {
        gl->t = old;
        return AMBS_ERR_OUT_OF_MEMORY;
    }
    gl->t.width = width;
    gl->t.height = height;
    ambs__gl_begin(gl, &s);
    gl->gl.ActiveTexture(AMBS__GL_TEXTURE0);
    r = ambs__gl_make_targets(gl);
    if (r != AMBS_OK) {
        ambs__gl_free_targets(gl);
        gl->t = old;
    } else {
        ambs__gl_delete_targets(&gl->gl, &old);
        ambs__gl_levels(gl, 1);
    }
    ambs__gl_end(gl, &s);
    return r;
}

AMBSHADOW_DEF unsigned int ambs_gl_texture(const ambs_gl *gl, ambs_gl_texture_id id)
{
    if (!gl || (int)id < 0 || id >= AMBS_GL_TEXTURE_COUNT) return 0;
    return gl->t.texture[id];
}

static ambs_result ambs__gl_check(const ambs_gl *g)
{
    if (!g) return AMBS_ERR_NULL_POINTER;
    return g->t.width ? AMBS_OK : AMBS_ERR_GL_NOT_SIZED;
}


AMBSHADOW_DEF ambs_result ambs_gl_upload(ambs_gl *gl, ambs_gl_texture_id id, const void *pixels,
                                         int stride)
{
    ambs__gl_state s;
    const ambs__gl_format *f;
    size_t st, row;
    ambs_result r;
    int y, w, h;
    if ((r = ambs__gl_check(gl)) != AMBS_OK) return r;
    if ((int)id < 0 || id >= AMBS_GL_TEXTURE_COUNT) return AMBS_ERR_BAD_ARGUMENT;
    f = &ambs__gl_formats[id];
    w = ambs__gl_w(gl, id);
    h = ambs__gl_h(gl, id);
    r = ambs__check_image(pixels, w, h, stride, f->bytes, f->type == AMBS__GL_FLOAT ? 4 : 1, &st);
    if (r != AMBS_OK) return r;
    row = f->packed ? 4 * (size_t)ambs__gl_texels(gl, id) : (size_t)w * (size_t)f->bytes; /* a packed row: its last texel padded */
    for (y = 0; y < h; ++y) { /* CPU row y is GL row h-1-y */
        unsigned char *to = gl->t.scratch + (size_t)(h - 1 - y) * row;
        memcpy(to, (const unsigned char *)pixels + (size_t)y * st, (size_t)w * (size_t)f->bytes);
        memset(to + (size_t)w * (size_t)f->bytes, 0, row - (size_t)w * (size_t)f->bytes);
    }
    ambs__gl_begin(gl, &s);
    gl->gl.ActiveTexture(AMBS__GL_TEXTURE0);
    gl->gl.BindTexture(AMBS__GL_TEXTURE_2D, gl->t.texture[id]);
    gl->gl.TexSubImage2D(AMBS__GL_TEXTURE_2D, 0, 0, 0, ambs__gl_texels(gl, id), h, f->format, f->type, gl->t.scratch);
    ambs__gl_end(gl, &s);
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_gl_read(ambs_gl *gl, ambs_gl_texture_id id, void *pixels, int stride)
{
    ambs__gl_state s;
    size_t st;
    ambs_result r;
    int bytes, x, y, w, h;
    if ((r = ambs__gl_check(gl)) != AMBS_OK) return r;
    if ((int)id < 0 || id >= AMBS_GL_TEXTURE_COUNT || id == AMBS_GL_DEPTH_F32)
        return AMBS_ERR_BAD_ARGUMENT;
    bytes = ambs__gl_formats[id].bytes;
    w = ambs__gl_w(gl, id);
    h = ambs__gl_h(gl, id);
    if ((r = ambs__check_image(pixels, w, h, stride, bytes, 1, &st)) != AMBS_OK) return r;
    ambs__gl_begin(gl, &s);
    /* One read of the whole image (a read per row costs a GPU round trip
       each); RGBA/UNSIGNED_BYTE is the one read format every GLES 3.0
       accepts. */
    gl->gl.BindFramebuffer(AMBS__GL_READ_FRAMEBUFFER, gl->t.fbo[id]);
    gl->gl.ReadPixels(0, 0, ambs__gl_texels(gl, id), h, AMBS__GL_RGBA, AMBS__GL_UNSIGNED_BYTE, gl->t.scratch);
    ambs__gl_end(gl, &s);
    for (y = 0; y < h; ++y) { /* GL row h-1-y is CPU row y */
        const unsigned char *src = gl->t.scratch + (size_t)(h - 1 - y) * (size_t)ambs__gl_texels(gl, id) * 4;
        unsigned char *dst = (unsigned char *)pixels + (size_t)y * st;
        if (bytes == 4 || ambs__gl_formats[id].packed) memcpy(dst, src, (size_t)w * (size_t)bytes); /* packed: in order */
        else for (x = 0; x < w; ++x) dst[x] = src[4 * x];
    }
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_gl_texture_from_rgba(ambs_gl *gl, ambs_image rgba, unsigned int *texture)
{
    const unsigned char *px = (const unsigned char *)rgba.pixels;
    const int width = rgba.width, height = rgba.height;
    ambs__gl_state s;
    size_t st;
    ambs_result r;
    int y;
    if (!gl || !texture) return AMBS_ERR_NULL_POINTER;
    if ((r = ambs__check_image(px, width, height, rgba.stride, 4, 1, &st)) != AMBS_OK) return r;
    if (width > gl->max_size || height > gl->max_size) return AMBS_ERR_BAD_SIZE; /* before any GL call */
    ambs__gl_begin(gl, &s);
    gl->gl.ActiveTexture(AMBS__GL_TEXTURE0);
    gl->gl.GenTextures(1, texture);
    gl->gl.BindTexture(AMBS__GL_TEXTURE_2D, *texture);
    gl->gl.TexParameteri(AMBS__GL_TEXTURE_2D, AMBS__GL_TEXTURE_MIN_FILTER, AMBS__GL_NEAREST);
    gl->gl.TexParameteri(AMBS__GL_TEXTURE_2D, AMBS__GL_TEXTURE_MAG_FILTER, AMBS__GL_NEAREST);
    gl->gl.TexImage2D(AMBS__GL_TEXTURE_2D, 0, AMBS__GL_RGBA8, width, height, 0, AMBS__GL_RGBA,
                     AMBS__GL_UNSIGNED_BYTE, NULL);
    /* sprite textures keep row 0 = top; rows of any stride in one call */
    gl->gl.PixelStorei(AMBS__GL_UNPACK_ROW_LENGTH, (int)(st / 4));
    if (st % 4 == 0)
        gl->gl.TexSubImage2D(AMBS__GL_TEXTURE_2D, 0, 0, 0, width, height, AMBS__GL_RGBA,
                            AMBS__GL_UNSIGNED_BYTE, px);
    else
        for (y = 0; y < height; ++y)
            gl->gl.TexSubImage2D(AMBS__GL_TEXTURE_2D, 0, 0, y, width, 1, AMBS__GL_RGBA,
                                AMBS__GL_UNSIGNED_BYTE, px + (size_t)y * st);
    ambs__gl_end(gl, &s);
    return AMBS_OK;
}

AMBSHADOW_DEF void ambs_gl_delete_texture(ambs_gl *gl, unsigned int texture)
{
    if (gl && texture) gl->gl.DeleteTextures(1, &texture);
}

/* Binds a program and the framebuffer it draws into at a viewport; the
   programs that scale to the viewport (composite, show) also get it as
   u_view. */
static void ambs__gl_use(ambs_gl *g, unsigned int program, unsigned int framebuffer, int x, int y, int w,
                         int h)
{
    g->gl.UseProgram(program);
    g->gl.BindFramebuffer(AMBS__GL_DRAW_FRAMEBUFFER, framebuffer);
    g->gl.Viewport(x, y, g->warming ? 1 : w, g->warming ? 1 : h);
}

static void ambs__gl_pass(ambs_gl *g, int prog, unsigned int framebuffer, int x, int y, int w,
                          int h)
{
    ambs__gl_use(g, g->program[prog], framebuffer, x, y, w, h);
    if (g->uniform[prog][AMBS__U_VIEW] >= 0) g->gl.Uniform4i(g->uniform[prog][AMBS__U_VIEW], x, y, w, h);
}

static void ambs__gl_bind_at(ambs_gl *g, int location, int unit, unsigned int texture)
{
    g->gl.ActiveTexture((unsigned int)(AMBS__GL_TEXTURE0 + unit));
    g->gl.BindTexture(AMBS__GL_TEXTURE_2D, texture);
    g->gl.Uniform1i(location, unit);
}

static void ambs__gl_bind(ambs_gl *g, int prog, int uniform, int unit, unsigned int texture)
{
    ambs__gl_bind_at(g, g->uniform[prog][uniform], unit, texture);
}

AMBSHADOW_DEF ambs_result ambs_gl_clear(ambs_gl *gl, const unsigned char rgba[4], unsigned char depth)
{
    ambs__gl_state s;
    float c[4], d[4];
    ambs_result r;
    int i;
    if ((r = ambs__gl_check(gl)) != AMBS_OK) return r;
    if (!rgba) return AMBS_ERR_NULL_POINTER;
    for (i = 0; i < 4; ++i) c[i] = (float)rgba[i] / 255.0f;
    d[0] = d[1] = d[2] = d[3] = (float)depth / 255.0f;
    ambs__gl_begin(gl, &s);
    gl->gl.BindFramebuffer(AMBS__GL_DRAW_FRAMEBUFFER, gl->t.fbo_sprites);
    gl->gl.ClearBufferfv(AMBS__GL_COLOR, 0, c);
    gl->gl.ClearBufferfv(AMBS__GL_COLOR, 1, d);
    ambs__gl_end(gl, &s);
    return AMBS_OK;
}

AMBSHADOW_DEF unsigned int ambs_gl_framebuffer(const ambs_gl *gl, ambs_gl_texture_id id)
{
    if (!gl || (int)id < 0 || id >= AMBS_GL_TEXTURE_COUNT) return 0;
    return gl->t.fbo[id];
}

AMBSHADOW_DEF unsigned int ambs_gl_sprite_framebuffer(const ambs_gl *gl) { return gl ? gl->t.fbo_sprites : 0; }

AMBSHADOW_DEF ambs_result ambs_gl_draw_sprites(ambs_gl *gl, const ambs_sprite *sprites,
                                               int count, int with_colour)
{
    ambs__gl_state s;
    ambs_result r;
    int prog = with_colour ? AMBS__PROG_SPRITE_BOTH : AMBS__PROG_SPRITE_DEPTH, i;
    const int *u;
    if ((r = ambs__gl_check(gl)) != AMBS_OK) return r;
    if (count < 0) return AMBS_ERR_BAD_SPRITE;
    if (count > 0 && !sprites) return AMBS_ERR_NULL_POINTER;
    /* A name GL does not know would draw nothing and leave an error in the
       caller's queue. */
    for (i = 0; i < count; ++i)
        if (!sprites[i].texture || !gl->gl.IsTexture(sprites[i].texture) || ambs__check_sprite_cell(&sprites[i]) != AMBS_OK)
            return AMBS_ERR_BAD_SPRITE;
    u = gl->uniform[prog];
    ambs__gl_begin(gl, &s);
    ambs__gl_pass(gl, prog, with_colour ? gl->t.fbo_sprites : gl->t.fbo[AMBS_GL_DEPTH], 0, 0, gl->t.width,
                  gl->t.height);
    if (with_colour) {
        /* Straight-alpha "over" for colour; on the depth target the fragment
           alpha is exactly 1 (write) or 0 (keep). */
        gl->gl.Enable(AMBS__GL_BLEND);
        gl->gl.BlendEquationSeparate(AMBS__GL_FUNC_ADD, AMBS__GL_FUNC_ADD);
        gl->gl.BlendFuncSeparate(AMBS__GL_SRC_ALPHA, AMBS__GL_ONE_MINUS_SRC_ALPHA, AMBS__GL_ONE,
                                AMBS__GL_ONE_MINUS_SRC_ALPHA);
    }
    gl->gl.Uniform2i(u[AMBS__U_TARGET], gl->t.width, gl->t.height);
    for (i = 0; i < count; ++i) {
        const ambs_sprite *sp = &sprites[i];
        int x0, y0, x1, y1, cell[4]; /* clipped on the CPU so no shader int can overflow */
        if (!ambs__clip_sprite(sp, gl->t.width, gl->t.height, &x0, &y0, &x1, &y1)) continue;
        ambs__gl_bind(gl, prog, AMBS__U_SPRITE, 0, sp->texture);
        gl->gl.Uniform4i(u[AMBS__U_RECT], x0, y0, x1 - x0, y1 - y0);
        ambs__sprite_cell(sp, cell);
        gl->gl.Uniform2i(u[AMBS__U_ORIGIN], sp->x, sp->y);
        gl->gl.Uniform1f(u[AMBS__U_LAYER], (float)sp->depth / 255.0f);
        gl->gl.Uniform4i(u[AMBS__U_CELL], cell[0], cell[1], cell[2], cell[3]);
        gl->gl.Uniform2i(u[AMBS__U_FLIP], (sp->flip & AMBS_FLIP_X) != 0, (sp->flip & AMBS_FLIP_Y) != 0);
        gl->gl.DrawArrays(AMBS__GL_TRIANGLE_STRIP, 0, 4);
    }
    ambs__gl_end(gl, &s);
    return AMBS_OK;
}

/* A caller's texture or framebuffer name: 0 (ours / the window) or one GL
   knows. */
static ambs_result ambs__gl_check_name(const ambs_gl *g, unsigned int name, int is_framebuffer)
{
    if (!name) return AMBS_OK;
    return (is_framebuffer ? g->gl.IsFramebuffer(name) : g->gl.IsTexture(name)) ? AMBS_OK
                                                                              : AMBS_ERR_GL_BAD_NAME;
}

/* A target's rectangle as a GL viewport (bottom-left origin, +y up). */
typedef struct ambs__gl_rect { unsigned int fbo; int x, y, w, h; } ambs__gl_rect;

static ambs_result ambs__gl_target_rect(const ambs_gl *g, const ambs_gl_target *t, ambs__gl_rect *out)
{
    static const ambs_gl_target window = {0, 0, 0, 0, 0, 0, 0};
    int fw, fh, w, h;
    ambs_result r;
    if (!t) t = &window;
    fw = t->fb_width ? t->fb_width : g->t.width;
    fh = t->fb_height ? t->fb_height : g->t.height;
    if (fw <= 0 || fh <= 0 || fw > AMBSHADOW_MAX_DIMENSION || fh > AMBSHADOW_MAX_DIMENSION ||
        t->x < 0 || t->y < 0 || t->x >= fw || t->y >= fh)
        return AMBS_ERR_BAD_SIZE;
    w = t->width ? t->width : fw - t->x;
    h = t->height ? t->height : fh - t->y;
    if (w <= 0 || h <= 0 || w > AMBSHADOW_MAX_DIMENSION || h > AMBSHADOW_MAX_DIMENSION) return AMBS_ERR_BAD_SIZE;
    if ((r = ambs__gl_check_name(g, t->framebuffer, 1)) != AMBS_OK) return r;
    out->fbo = t->framebuffer;
    out->x = t->x;
    out->y = fh - t->y - h; /* may lie partly outside: GL clips */
    out->w = w;
    out->h = h;
    return AMBS_OK;
}

/* A framebuffer the caller gives as a target is complete: drawing into an
   incomplete one (the default framebuffer too, which a surfaceless context
   lacks) is a GL error, so the call refuses it instead. */
static ambs_result ambs__gl_target_complete(const ambs_gl *g, unsigned int framebuffer)
{
    int bound = 0;
    unsigned int status;
    g->gl.GetIntegerv(AMBS__GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    g->gl.BindFramebuffer(AMBS__GL_DRAW_FRAMEBUFFER, framebuffer);
    status = g->gl.CheckFramebufferStatus(AMBS__GL_DRAW_FRAMEBUFFER);
    g->gl.BindFramebuffer(AMBS__GL_DRAW_FRAMEBUFFER, (unsigned int)bound);
    return status == AMBS__GL_FRAMEBUFFER_COMPLETE ? AMBS_OK : AMBS_ERR_GL_FRAMEBUFFER;
}

/* Everything a chain needs, defaults filled in and checked, so that
   run_passes can check all before it draws anything. */
typedef struct ambs__gl_chain {
    const ambs_ambient_plan *ambient;
    const ambs_blur_plan *blur;
    ambs_composite_params composite;
    unsigned int depth, depth8, colour;
    int depth_is_float;
    ambs__gl_rect rect;
} ambs__gl_chain;

static ambs_result ambs__gl_chain_init(const ambs_gl *g, const ambs_gl_passes *p, ambs__gl_chain *c)
{
    static const ambs_gl_passes defaults = {NULL, NULL, NULL, 0, 0, 0, {0, 0, 0, 0, 0, 0, 0}};
    ambs_result r;
    if ((r = ambs__gl_check(g)) != AMBS_OK) return r;
    if (!p) p = &defaults;
    c->ambient = p->ambient ? p->ambient : &g->default_ambient;
    c->blur = p->blur ? p->blur : &g->default_blur;
    c->composite = p->composite ? *p->composite : ambs_composite_default();
    c->depth_is_float = p->depth_is_float;
    c->depth8 = p->depth_texture && !c->depth_is_float ? p->depth_texture : g->t.texture[AMBS_GL_DEPTH];
    c->depth = p->depth_texture ? p->depth_texture
                                : g->t.texture[c->depth_is_float ? AMBS_GL_DEPTH_F32 : AMBS_GL_DEPTH];
    c->colour = p->colour_texture ? p->colour_texture : g->t.texture[AMBS_GL_COLOUR];
    if ((r = ambs__check_plan(c->ambient)) != AMBS_OK || (r = ambs__check_blur_plan(c->blur)) != AMBS_OK ||
        (r = ambs__check_composite(&c->composite)) != AMBS_OK ||
        (r = (c->depth_is_float != 0 && c->depth_is_float != 1) || (c->ambient->half_resolution && c->depth_is_float)
                 ? AMBS_ERR_BAD_ARGUMENT
                 : AMBS_OK) != AMBS_OK ||
        (r = ambs__gl_check_name(g, p->depth_texture, 0)) != AMBS_OK ||
        (r = ambs__gl_check_name(g, p->colour_texture, 0)) != AMBS_OK)
        return r;
    return ambs__gl_target_rect(g, &p->target, &c->rect);
}

/* A layer table's level_of as a 256 x 1 R8 texture, bound on `unit` (made
   the first time, uploaded again only when the table changes). */
static void ambs__gl_bind_levels(ambs_gl *g, const ambs_ambient_plan *plan, int unit)
{
    const ambs__gl_table *gl = &g->gl;
    gl->ActiveTexture((unsigned int)(AMBS__GL_TEXTURE0 + unit));
    if (!g->levels) {
        gl->GenTextures(1, &g->levels);
        gl->BindTexture(AMBS__GL_TEXTURE_2D, g->levels);
        gl->TexParameteri(AMBS__GL_TEXTURE_2D, AMBS__GL_TEXTURE_MIN_FILTER, AMBS__GL_NEAREST);
        gl->TexParameteri(AMBS__GL_TEXTURE_2D, AMBS__GL_TEXTURE_MAG_FILTER, AMBS__GL_NEAREST);
        gl->TexImage2D(AMBS__GL_TEXTURE_2D, 0, AMBS__GL_R8, 256, 1, 0, AMBS__GL_RED, AMBS__GL_UNSIGNED_BYTE,
                       plan->level_of);
        memcpy(g->levels_held, plan->level_of, 256);
        return;
    }
    gl->BindTexture(AMBS__GL_TEXTURE_2D, g->levels);
    if (memcmp(g->levels_held, plan->level_of, 256) != 0) {
        gl->TexSubImage2D(AMBS__GL_TEXTURE_2D, 0, 0, 0, 256, 1, AMBS__GL_RED, AMBS__GL_UNSIGNED_BYTE, plan->level_of);
        memcpy(g->levels_held, plan->level_of, 256);
    }
}

/* The depth window of this size, made on its first use (only the 8-bit
   ambient of one subset at full size without a table reads it, SEED's:
   4 bytes a pixel no other plan pays for, but for ambs_gl_resize's draw
   of SEED, which makes it); 0 where it cannot be (a map within 3
   texels of the driver's limit; no memory, which shows as an incomplete
   framebuffer, as for ambs_gl_resize), and then never tried again at this
   size. */
static int ambs__gl_window(ambs_gl *g)
{
    if (g->t.window || g->t.window_failed) return g->t.window != 0;
    if (g->t.width + 3 <= g->max_size) {
        ambs__gl_texture(g, &g->t.window, &ambs__gl_formats[AMBS_GL_COLOUR], g->t.width + 3, g->t.height);
        if (ambs__gl_framebuffer_of(g, &g->t.fbo_window, g->t.window) == AMBS_OK) return 1;
        g->gl.DeleteFramebuffers(1, &g->t.fbo_window);
        g->gl.DeleteTextures(1, &g->t.window);
        g->t.fbo_window = g->t.window = 0;
    }
    g->t.window_failed = 1;
    return 0;
}

/* The ambient into RAW_AMBIENT; a half-resolution plan's into
   HALF_AMBIENT first, then the nearest-depth upsample. */
static void ambs__gl_ambient_pass(ambs_gl *g, const ambs__gl_chain *c)
{
    const ambs_ambient_plan *plan = c->ambient;
    int offsets[2 * AMBS_MAX_SAMPLES], layer_pattern[2 * AMBS_MAX_LAYERS], layer_depth[AMBS_MAX_LAYERS], i;
    int odd_origins = 0;
    float uv[2 * AMBS_MAX_SAMPLES];
    int prog = c->depth_is_float ? AMBS__PROG_AMBIENT_F32 : AMBS__PROG_AMBIENT_U8;
    ambs_gl_texture_id to = plan->half_resolution ? AMBS_GL_HALF_AMBIENT : AMBS_GL_RAW_AMBIENT;
    /* the plan's structure compiled in where it can be, else every value
       as a uniform: the same uniforms either way (a name the program lacks
       is -1, which GL ignores) */
    const ambs__gl_special *sp = c->depth_is_float ? NULL : ambs__gl_special_for(g, plan, NULL, 0);
    const int *u;
    float window_tap[2 * AMBS_MAX_SAMPLES];
    if (sp && sp->uniform[0][AMBS__U_WINDOW] >= 0) { /* the program reads the depth window: draw it */
        if (!ambs__gl_window(g)) sp = NULL; /* (none: the uniform program, which reads a pixel a fetch) */
        else {
            ambs__gl_pass(g, AMBS__PROG_DEPTH_WINDOW, g->t.fbo_window, 0, 0, g->t.width + 3, g->t.height);
            ambs__gl_bind(g, AMBS__PROG_DEPTH_WINDOW, AMBS__U_DEPTH, 0, c->depth);
            g->gl.DrawArrays(AMBS__GL_TRIANGLES, 0, 3);
        }
    }
    u = sp ? sp->uniform[0] : g->uniform[prog];
    ambs__gl_use(g, sp ? sp->program[0] : g->program[prog], g->t.fbo[to], 0, 0, ambs__gl_texels(g, to),
                 ambs__gl_h(g, to));
    /* GL rows run bottom-up, so a screen offset dy is -dy in texels. */
    for (i = 0; i < plan->count * (plan->interleave ? 4 : 1); ++i) {
        offsets[2 * i] = plan->dx[i];
        offsets[2 * i + 1] = -plan->dy[i];
        /* one add a tap in the shader; a tap lands at most a rounding's
           width from a texel centre, half a texel from its edges */
        uv[2 * i] = (float)plan->dx[i] / (float)g->t.width;
        uv[2 * i + 1] = (float)-plan->dy[i] / (float)g->t.height;
        /* in the window, from the fragment's 4 pixels' texel (4 x + 3) */
        window_tap[2 * i] = (1.5f + (float)plan->dx[i]) / (float)(g->t.width + 3);
        window_tap[2 * i + 1] = uv[2 * i + 1];
    }
    ambs__gl_bind_at(g, u[AMBS__U_DEPTH], 0, c->depth);
    if (u[AMBS__U_WINDOW] >= 0) {
        ambs__gl_bind_at(g, u[AMBS__U_WINDOW], 2, g->t.window);
        g->gl.Uniform1f(u[AMBS__U_WINDOW_SCALE],
                        (float)(4 * ambs__gl_texels(g, AMBS_GL_RAW_AMBIENT)) / (float)(g->t.width + 3));
        g->gl.Uniform2fv(u[AMBS__U_WINDOW_TAP], plan->count, window_tap);
    }
    g->gl.Uniform1i(u[AMBS__U_COUNT], plan->count);
    g->gl.Uniform2iv(u[AMBS__U_OFFSET], plan->count * (plan->interleave ? 4 : 1), offsets);
    g->gl.Uniform2fv(u[AMBS__U_OFFSET_UV], plan->count * (plan->interleave ? 4 : 1), uv);
    g->gl.Uniform1i(u[AMBS__U_INTERLEAVE], plan->interleave);
    g->gl.Uniform2i(u[AMBS__U_PATTERN], plan->pattern_x, plan->pattern_y);
    for (i = 0; i < AMBS_MAX_LAYERS; ++i) { /* each layer's origin; the table's depths */
        layer_pattern[2 * i] = plan->layer_pattern_x[i];
        layer_pattern[2 * i + 1] = plan->layer_pattern_y[i];
        layer_depth[i] = plan->layers[i];
        odd_origins |= (plan->layer_pattern_x[i] | plan->layer_pattern_y[i]) & 1;
    }
    g->gl.Uniform4iv(u[AMBS__U_LAYER_PATTERN], AMBS_MAX_LAYERS / 2, layer_pattern);
    g->gl.Uniform1i(u[AMBS__U_LAYER_ORIGINS], odd_origins);
    if (c->depth_is_float) {
        float layers[AMBS_MAX_LAYERS];
        for (i = 0; i < plan->layer_count; ++i) layers[i] = (float)plan->layers[i];
        g->gl.Uniform1f(u[AMBS__U_TAP_WEIGHT], plan->tap_weight);
        g->gl.Uniform1f(u[AMBS__U_THRESHOLD], plan->threshold);
        g->gl.Uniform1f(u[AMBS__U_CUTOFF], plan->cutoff);
        g->gl.Uniform1f(u[AMBS__U_DEPTH_SCALE], plan->depth_scale);
        g->gl.Uniform1i(u[AMBS__U_LAYER_COUNT], plan->layer_count);
        if (plan->layer_count) g->gl.Uniform1fv(u[AMBS__U_LAYERS], plan->layer_count, layers);
    } else {
        g->gl.Uniform1i(u[AMBS__U_LEVEL_MIN], plan->level_min);
        g->gl.Uniform1i(u[AMBS__U_LEVEL_MAX], plan->level_max);
        g->gl.Uniform1i(u[AMBS__U_CUTOFF_Q], plan->cutoff_q);
        g->gl.Uniform1i(u[AMBS__U_SPACING], plan->layer_spacing);
        g->gl.Uniform1i(u[AMBS__U_HALF], plan->half_resolution);
        g->gl.Uniform1i(u[AMBS__U_LAYERED], plan->layer_count != 0);
        g->gl.Uniform1i(u[AMBS__U_LAYER_COUNT], plan->layer_count);
        g->gl.Uniform4iv(u[AMBS__U_LAYER_DEPTH], AMBS_MAX_LAYERS / 4, layer_depth);
        if (plan->layer_count) {
            ambs__gl_bind_levels(g, plan, 1);
            g->gl.Uniform1i(u[AMBS__U_LEVELS], 1);
        }
    }
    g->gl.DrawArrays(AMBS__GL_TRIANGLES, 0, 3);
    if (!plan->half_resolution) return;
    ambs__gl_pass(g, AMBS__PROG_UPSAMPLE, g->t.fbo[AMBS_GL_RAW_AMBIENT], 0, 0,
                  ambs__gl_texels(g, AMBS_GL_RAW_AMBIENT), g->t.height);
    ambs__gl_bind(g, AMBS__PROG_UPSAMPLE, AMBS__U_SRC, 0, g->t.texture[AMBS_GL_HALF_AMBIENT]);
    ambs__gl_bind(g, AMBS__PROG_UPSAMPLE, AMBS__U_DEPTH, 1, c->depth);
    g->gl.DrawArrays(AMBS__GL_TRIANGLES, 0, 3);
}

static void ambs__gl_blur_passes(ambs_gl *g, const ambs__gl_chain *c)
{
    const ambs_blur_plan *plan = c->blur;
    const ambs__gl_special *sp = ambs__gl_special_for(g, NULL, plan, 0); /* as for the ambient */
    float weight[2 * AMBS_MAX_BLUR_RADIUS + 1];
    int pass, k;
    for (k = 0; k <= 2 * plan->radius; ++k) weight[k] = (float)plan->weight[k]; /* exact: <= 2^16 */
    for (pass = 0; pass < 2; ++pass) {
        ambs_gl_texture_id src = pass ? AMBS_GL_BLUR_TMP : AMBS_GL_RAW_AMBIENT;
        ambs_gl_texture_id to = pass ? AMBS_GL_AMBIENT : AMBS_GL_BLUR_TMP;
        const int *u = sp ? sp->uniform[pass] : g->uniform[AMBS__PROG_BLUR];
        if (pass == 0 && plan->depth_aware) { /* the depth 4 pixels a texel, as the maps: for both passes */
            ambs__gl_pass(g, AMBS__PROG_DEPTH_PACKED, g->t.fbo_depth4, 0, 0, ambs__gl_texels(g, AMBS_GL_AMBIENT),
                          g->t.height);
            ambs__gl_bind(g, AMBS__PROG_DEPTH_PACKED, AMBS__U_DEPTH, 0, c->depth8);
            g->gl.DrawArrays(AMBS__GL_TRIANGLES, 0, 3);
        }
        ambs__gl_use(g, sp ? sp->program[pass] : g->program[AMBS__PROG_BLUR], g->t.fbo[to], 0, 0,
                     ambs__gl_texels(g, to), g->t.height);
        g->gl.Uniform2i(u[AMBS__U_SIZE], g->t.width, g->t.height);
        ambs__gl_bind_at(g, u[AMBS__U_SRC], 0, g->t.texture[src]);
        ambs__gl_bind_at(g, u[AMBS__U_DEPTH], 1, g->t.depth4);
        g->gl.Uniform2i(u[AMBS__U_DIR], pass ? 0 : 1, pass ? 1 : 0);
        g->gl.Uniform1i(u[AMBS__U_RADIUS], plan->radius);
        g->gl.Uniform1fv(u[AMBS__U_WEIGHT], 2 * plan->radius + 1, weight);
        g->gl.Uniform1i(u[AMBS__U_AWARE], plan->depth_aware);
        g->gl.Uniform1i(u[AMBS__U_TOLERANCE], plan->tolerance_levels);
        g->gl.DrawArrays(AMBS__GL_TRIANGLES, 0, 3);
    }
}

static void ambs__gl_composite_pass(ambs_gl *g, const ambs__gl_chain *c)
{
    const ambs__gl_rect *t = &c->rect;
    const int strength_q = ambs__strength_q(&c->composite);
    const int plain = strength_q == 255 && !c->composite.tint[0] && !c->composite.tint[1] && !c->composite.tint[2];
    const int prog = AMBS__PROG_COMPOSITE + (t->w == g->t.width && t->h == g->t.height) + 2 * plain;
    const int *u = g->uniform[prog];
    ambs__gl_pass(g, prog, t->fbo, t->x, t->y, t->w, t->h);
    if (c->composite.blend == AMBS_BLEND_OVER) { /* premultiplied "over" (section 8) */
        g->gl.Enable(AMBS__GL_BLEND);
        g->gl.BlendEquationSeparate(AMBS__GL_FUNC_ADD, AMBS__GL_FUNC_ADD);
        g->gl.BlendFuncSeparate(AMBS__GL_ONE, AMBS__GL_ONE_MINUS_SRC_ALPHA, AMBS__GL_ONE,
                                AMBS__GL_ONE_MINUS_SRC_ALPHA);
    }
    ambs__gl_bind(g, prog, AMBS__U_COLOUR, 0, c->colour);
    ambs__gl_bind(g, prog, AMBS__U_AMBIENT, 1, g->t.texture[AMBS_GL_AMBIENT]);
    g->gl.Uniform2i(u[AMBS__U_SIZE], g->t.width, g->t.height);
    g->gl.Uniform1i(u[AMBS__U_STRENGTH], strength_q);
    g->gl.Uniform3i(u[AMBS__U_TINT], c->composite.tint[0], c->composite.tint[1], c->composite.tint[2]);
    g->gl.DrawArrays(AMBS__GL_TRIANGLES, 0, 3);
    g->gl.Disable(AMBS__GL_BLEND);
}

/* The ambient and blur passes of these plans over the first texel of
   the context's new maps (which hold nothing yet), where their programs
   are made: a driver that compiles a program's code for the state it
   draws in at its first draw (llvmpipe does) does it now, not in the
   first frame. A program the cache has let go is not made again here
   (so that a resize compiles nothing), and the cache's order is kept.
   The composite draws into the caller's target, so not it. */
static void ambs__gl_warm(ambs_gl *g, const ambs_ambient_plan *ambient, const ambs_blur_plan *blur)
{
    unsigned long used[AMBS__GL_SPECIAL], then = g->clock;
    ambs__gl_chain c;
    int i;
    if (!ambs__gl_special_held(g, ambient, NULL) || !ambs__gl_special_held(g, NULL, blur)) return;
    for (i = 0; i < AMBS__GL_SPECIAL; ++i) used[i] = g->special[i].used;
    memset(&c, 0, sizeof c);
    c.ambient = ambient;
    c.blur = blur;
    c.depth = c.depth8 = g->t.texture[AMBS_GL_DEPTH];
    g->warming = 1;
    ambs__gl_ambient_pass(g, &c);
    ambs__gl_blur_passes(g, &c);
    g->warming = 0;
    for (i = 0; i < AMBS__GL_SPECIAL; ++i) g->special[i].used = used[i];
    g->clock = then;
}

/* Checks the chain, then runs the passes in mask (1 ambient, 2 blur,
   4 composite) inside one state save. */
/* The passes one call runs (a mask). */
typedef enum ambs__gl_pass_mask {
    AMBS__GL_PASS_AMBIENT = 1,
    AMBS__GL_PASS_BLUR = 2,
    AMBS__GL_PASS_COMPOSITE = 4,
    AMBS__GL_PASS_ALL = 7
} ambs__gl_pass_mask;

static ambs_result ambs__gl_run(ambs_gl *g, const ambs_gl_passes *p, int mask)
{
    ambs__gl_state s;
    ambs__gl_chain c;
    ambs_result r;
    if ((r = ambs__gl_chain_init(g, p, &c)) != AMBS_OK) return r;
    if ((mask & AMBS__GL_PASS_COMPOSITE) && (r = ambs__gl_target_complete(g, c.rect.fbo)) != AMBS_OK) return r;
    ambs__gl_begin(g, &s);
    if (mask & AMBS__GL_PASS_AMBIENT) ambs__gl_ambient_pass(g, &c);
    if (mask & AMBS__GL_PASS_BLUR) ambs__gl_blur_passes(g, &c);
    if (mask & AMBS__GL_PASS_COMPOSITE) ambs__gl_composite_pass(g, &c);
    ambs__gl_end(g, &s);
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_gl_prepare(ambs_gl *gl, const ambs_gl_passes *passes)
{
    ambs__gl_chain c;
    ambs__gl_state s;
    ambs_result r;
    if ((r = ambs__gl_chain_init(gl, passes, &c)) != AMBS_OK) return r;
    ambs__gl_begin(gl, &s); /* a link leaves nothing bound, but be sure */
    r = (c.depth_is_float || ambs__gl_special_for(gl, c.ambient, NULL, 0)) && ambs__gl_special_for(gl, NULL, c.blur, 0) &&
                (c.depth_is_float || ambs__gl_special_for(gl, c.ambient, NULL, 1)) && ambs__gl_special_for(gl, NULL, c.blur, 1)
            ? AMBS_OK : AMBS_ERR_GL_COMPILE;
    ambs__gl_end(gl, &s);
    return r;
}

AMBSHADOW_DEF ambs_result ambs_gl_ambient(ambs_gl *gl, const ambs_gl_passes *passes)
{
    return ambs__gl_run(gl, passes, AMBS__GL_PASS_AMBIENT);
}
AMBSHADOW_DEF ambs_result ambs_gl_blur(ambs_gl *gl, const ambs_gl_passes *passes)
{
    return ambs__gl_run(gl, passes, AMBS__GL_PASS_BLUR);
}
AMBSHADOW_DEF ambs_result ambs_gl_composite(ambs_gl *gl, const ambs_gl_passes *passes)
{
    return ambs__gl_run(gl, passes, AMBS__GL_PASS_COMPOSITE);
}
AMBSHADOW_DEF ambs_result ambs_gl_run_passes(ambs_gl *gl, const ambs_gl_passes *passes)
{
    return ambs__gl_run(gl, passes, AMBS__GL_PASS_ALL);
}

AMBSHADOW_DEF ambs_result ambs_gl_show(ambs_gl *gl, ambs_gl_texture_id id, const ambs_gl_target *target)
{
    ambs__gl_state s;
    ambs__gl_rect t;
    ambs_result r;
    if ((r = ambs__gl_check(gl)) != AMBS_OK) return r;
    if ((int)id < 0 || id >= AMBS_GL_TEXTURE_COUNT || id == AMBS_GL_DEPTH_F32)
        return AMBS_ERR_BAD_ARGUMENT;
    if ((r = ambs__gl_target_rect(gl, target, &t)) != AMBS_OK || (r = ambs__gl_target_complete(gl, t.fbo)) != AMBS_OK)
        return r;
    ambs__gl_begin(gl, &s);
    ambs__gl_pass(gl, AMBS__PROG_SHOW, t.fbo, t.x, t.y, t.w, t.h);
    ambs__gl_bind(gl, AMBS__PROG_SHOW, AMBS__U_SRC, 0, gl->t.texture[id]);
    gl->gl.Uniform1i(gl->uniform[AMBS__PROG_SHOW][AMBS__U_GREY], id != AMBS_GL_COLOUR);
    gl->gl.Uniform1i(gl->uniform[AMBS__PROG_SHOW][AMBS__U_PACKED], ambs__gl_formats[id].packed);
    gl->gl.Uniform2i(gl->uniform[AMBS__PROG_SHOW][AMBS__U_SIZE], ambs__gl_w(gl, id), ambs__gl_h(gl, id));
    gl->gl.DrawArrays(AMBS__GL_TRIANGLES, 0, 3);
    ambs__gl_end(gl, &s);
    return AMBS_OK;
}

#endif /* AMBSHADOW_NO_GL */

#endif /* !AMBS__T */
#ifdef AMBS__T /* ---- one target's kernel table, at the end of its kernels ---- */
#define ambs__v_runs AMBS__V(runs)
static int ambs__v_runs(void)
{
    return AMBS__VC(RUNS);
}
static const ambs__kernels AMBS__V(kernels) = {
#if AMBS__DISPATCH
    AMBS__VC(NAME) " (run-time dispatch)",
#else
    AMBS__VC(NAME),
#endif
    ambs__v_runs, ambs__v_ambient_span, ambs__v_ambient_span_il, ambs__v_ambient_span_flip,
#if AMBS__F32
    ambs__v_ambient_f32_span,
#else
    NULL,
#endif
#if AMBS__TABLE8
    ambs__v_level_map,
#else
    NULL,
#endif
    ambs__v_blur_span, ambs__v_composite_span, ambs__v_unshaded, AMBS__BEST_SO_FAR};
#endif /* AMBS__T */
#ifndef AMBS__T

/* ==========================================================================
   [11] THE TARGETS: each pass's kernels, compiled once per target
   The header includes itself here once per vector target the build
   compiles (see block [1]): the kernels in blocks [3] to [6] come out once
   per target, each with its table, linked to the ones before
   (AMBS__BEST_SO_FAR); then the run-time choice and ambs_cpu_path(). An
   AVX2 build needs no SSE2 kernel, nor an AVX-512 build an AVX2 one.
   ========================================================================== */

#ifndef AMBSHADOW_HEADER_FILE
#define AMBSHADOW_HEADER_FILE "ambshadow.h"
#endif
#define AMBS__BEST_SO_FAR NULL
#if defined(AMBS__SSE2) && AMBS__AVX2 != 1
#define AMBS__T s2
#include AMBSHADOW_HEADER_FILE /* renamed the header? define AMBSHADOW_HEADER_FILE */
#undef AMBS__T
#undef AMBS__BEST_SO_FAR
#define AMBS__BEST_SO_FAR (&ambs__s2_kernels)
#endif
#if defined(AMBS__AVX2) && AMBS__AVX512 != 1
#define AMBS__T a2
#include AMBSHADOW_HEADER_FILE /* renamed the header? define AMBSHADOW_HEADER_FILE */
#undef AMBS__T
#undef AMBS__BEST_SO_FAR
#define AMBS__BEST_SO_FAR (&ambs__a2_kernels)
#endif
#ifdef AMBS__AVX512
#define AMBS__T a5
#include AMBSHADOW_HEADER_FILE /* renamed the header? define AMBSHADOW_HEADER_FILE */
#undef AMBS__T
#undef AMBS__BEST_SO_FAR
#define AMBS__BEST_SO_FAR (&ambs__a5_kernels)
#endif
#ifdef AMBS__NEON
#define AMBS__T ne
#include AMBSHADOW_HEADER_FILE /* renamed the header? define AMBSHADOW_HEADER_FILE */
#undef AMBS__T
#undef AMBS__BEST_SO_FAR
#define AMBS__BEST_SO_FAR (&ambs__ne_kernels)
#endif
#ifdef AMBS__WASM
#define AMBS__T wa
#include AMBSHADOW_HEADER_FILE /* renamed the header? define AMBSHADOW_HEADER_FILE */
#undef AMBS__T
#undef AMBS__BEST_SO_FAR
#define AMBS__BEST_SO_FAR (&ambs__wa_kernels)
#endif

static const ambs__kernels *ambs__best_kernels(void)
{
    const ambs__kernels *v = AMBS__BEST_SO_FAR;
    while (v && !v->runs()) v = v->below;
    return v;
}

AMBSHADOW_DEF const char *ambs_cpu_path(void)
{
    const ambs__kernels *v = ambs__best_kernels();
    return v ? v->path : "scalar";
}

#if defined(__clang__) && !defined(__wasm__)
#pragma float_control(pop)
#endif

#ifdef __cplusplus
}
#endif
#endif /* !AMBS__T */
#endif /* AMBSHADOW_IMPLEMENTATION */

/*
   ======================================================================
   APPENDIX: SECTION 8, EXACTNESS (the formulas every path computes)
   ======================================================================
   8-bit ambient (ambs_ambient_u8). With b the pixel's depth level, d_i the
   level at sample i, L = d_i - b (an integer in -255..255) and S the layer
   spacing (1..255, default 4), a gap of L levels is L * 4 / S of the
   seed's levels:
       L contributes  iff  threshold*255 < L*4/S < cutoff*255
   decided exactly once per plan (level_min = floor(threshold*255*S/4) + 1,
   level_max = min(255, ceil(cutoff*255*S/4) - 1), exact in double), and it
   darkens by (cutoff*255 - L*4/S) seed levels, in 1/256-level fixed point:
       cutoff_q = floor(cutoff * 255 * 256 + 0.5)
       n, SL    = the number of contributing samples, and their SUM of L
       sum      = n * cutoff_q - floor((1024 * SL + floor(S/2)) / S)
       ambient  = (max(0, 255*256 - sum) + 128) >> 8        (0..255)
   The one rounding, 1024 * SL / S to the nearest integer, never meets a
   tie; with S = 4 it is 256 * SL and sum is SUM (cutoff_q - 256 L), the
   seed's per-sample terms. Layers S levels apart with spacing S give
   exactly the bytes of layers 4 levels apart with spacing 4: the seed's
   look at any spacing. All sums are exact 32-bit integers (at most 64
   samples).

   ambs_ambient_u8 is the fast path (the vector kernels of the SIMD layer,
   or unclamped scalar loops), ambs_ambient_u8_reference_rows the scalar
   transcription above; the tests (every target: SSE2, AVX2, AVX-512BW,
   NEON under qemu, WASM in node) and the fuzzer hold them to the same bytes. Speed:
   docs/bench.md, written by make bench.

   Float ambient (ambs_ambient_f32) runs the seed's expressions in single
   precision, in sample order:  a = 1; diff = (d_i - b) * (4 / S);
   if (diff < cutoff && diff > threshold) a -= cutoff - diff;  then clamp
   to [0, 1]. Any comparison with NaN is false, so a NaN or infinite depth
   casts and receives nothing; the output is never NaN. ambs_ambient_f32
   is the fast path (the same operations in vector lanes, no clamp a tap in
   the interior; scalar on ARMv7, whose NEON flushes denormals),
   ambs_ambient_f32_reference_rows the transcription; they give the same
   floats (tested, NaN, infinities and denormals among the depths) where
   the compiler keeps each operation separate: GCC in ISO C modes, clang
   always (the implementation turns its contraction off); a GCC GNU-mode
   build for an FMA target (-std=gnu99 -march=native) fuses a * b - c and
   wants -ffp-contract=off for the same floats.

   Blur (ambs_blur_u8). Weights w_k = exp(-k^2 / (2 sigma^2)), k = -R..R,
   R = ceil(3 sigma) (64 at most: the float nearest 64/3 lies above it),
   quantised to q_k = floor(w_k / SUM w * 65536 + 0.5);
   the centre weight takes the rounding remainder so the q_k sum to exactly
   65536. Horizontal pass then vertical pass, each with clamp to edge and
   an 8-bit result (the same bytes a GPU ping-pong through 8-bit
   texels gives):
       out = (SUM q_k * v_k + 32768) >> 16
   Depth-aware: a tap counts only if |depth_tap - depth_centre| <= tol,
   tol = floor(depth_tolerance * 255); with Q = SUM of the counted q_k:
       out = (2 * SUM q_k * v_k + Q) / (2 * Q)     (round half up)
   With every tap counted that equals the plain blur.
   ambs_blur_u8 and its _rows passes are the fast path (the SIMD layer's
   kernel, the border pixels' taps from clamped copies or rows; along a
   row two taps of one pixel a 16-bit pair, down the columns the two taps
   of equal weight added first; for the depth-aware blur the same kernel,
   and where a block's taps may cross a depth edge (a depth more than
   tolerance / 2 from the first tap's along a row; down the columns, two
   adjacent rows of its window more than floor(tolerance / R) apart in
   some lane: R such steps keep every tap within tolerance of the centre;
   near the top and bottom rows a lane's depths more than tolerance
   apart) the same kernel over the kept taps and their weights (for a
   symmetric plan with every weight below 32768, every sigma from about
   0.8, the kept weights of two terms' four taps at once from a 16-entry
   table of their sums indexed by which of them are kept (on AVX-512
   instead six terms' taps, then their twins, from one 64-entry table);
   on SSE2, which has no byte table lookup, and for any other plan, each
   term's count of kept taps times its weight), with the division above per lane in
   floats, exactly (the target's division;
   ARMv7's NEON, which has none, a reciprocal and one integer step),
   ambs_blur_u8_reference the transcription above, held to the same bytes
   by the tests.

   Composite (ambs_composite), per pixel with a = blurred ambient:
       div255(x) = (x + 127) / 255      (exact round-to-nearest, x <= 65025)
       s  = floor(strength * 255 + 0.5)
       ae = 255 - div255((255 - a) * s)          shade scaled by strength
       f  = ae + div255((255 - ae) * tint_c)     shadow colour tint_c
       out_c = div255(c * f),  out_alpha = alpha          (AMBS_BLEND_REPLACE)
   With strength 1 and tint black: out_c = round(c * a / 255).
   AMBS_BLEND_OVER puts that over what out already holds, with A = alpha:
       out_c = min(255, div255(c * f) + div255(out_c * (255 - A)))
       out_alpha = A + div255(out_alpha * (255 - A))
   i.e. the colour image counts as premultiplied, which is exactly what
   the colour pass's "over" into a transparent (0, 0, 0, 0) image makes;
   where A = 0 the caller's pixel is kept, where A = 255 replaced. The GL
   path does it with blending (ONE, ONE_MINUS_SRC_ALPHA): within 1 level.

   Colour pass: out_c = div255(src_c * A + dst_c * (255 - A)),
   out_alpha = A + div255(dst_alpha * (255 - A)), A = sprite alpha; the depth
   byte is written where A >= 128 (alpha rounded to 0 or 1).

   Row ranges: the ambient (8-bit and float, fast and reference), the
   upsample, the composite (fast and reference) and ambs_shade have a _rows
   form computing rows y0..y1-1 only; the bytes do not depend on how a
   frame is split. The blur is two phases: run ambs_blur_u8_h_rows over all
   rows (split as you like), then ambs_blur_u8_v_rows. The sprites, the
   downsample and the float blur run whole (each scalar: its own
   reference), as does ambs_blur_u8_reference (its two passes need the
   whole image between them).

   On 32-bit x86 with x87 maths (FLT_EVAL_METHOD 2) the float path may
   round differently; the 8-bit paths are exact everywhere.

   N taps (ambs_ambient_params.sample_count; 16 for the seed) weigh 16 / N
   each, so every set darkens like the seed's 16. With sum as above:
       ambient  = floor((max(0, 65280 N - 16 sum) + 128 N) / (256 N))
   which for N = 16 is exactly the formula above (its bytes). Interleaved,
   pixel (x, y) takes subset k = ((x + pattern_x) & 1) + 2 ((y +
   pattern_y) & 1), points 4i + k of the given 4N. Half resolution: the
   plan's offsets are floor(offset / 2 + s spread / 2 + 0.5); half(i, j) =
   depth(2i, 2j); full pixel (x, y) takes the half ambient of the first of
   the candidates (x>>1, y>>1), (c1, y>>1), (x>>1, r1), (c1, r1), with c1 =
   x>>1 + 1 for odd x, x>>1 - 1 for even x (clamped; r1 likewise), whose
   depth(2c, 2r) is nearest depth(x, y). Float path: each casting tap
   subtracts (cutoff - diff) * 16 / N.

   The converged reference (ambs_ambient_converged): the expectation of
   that estimator for points uniform over the (elliptical) disc. Offset q
   gets the share w_q of the unit disc whose point s lands on q =
   floor(offset + s * spread + 0.5), computed in double (1024 strips of s_x
   per cell column, each strip's chord split exactly between cells); then
       ambient = max(0, 255 - 16 SUM_q w_q (cutoff_q - 1024 L_q / S) / 256)
   over the q whose L_q casts, as a float in levels. The error measure
   (ambs_measure_error) compares an 8-bit map with it: max and mean of
   |map - ref|, PSNR, and the mean over the pixels below 255 in either.

   Box blur: weights floor(65536 / (2r + 1) + 0.5), the centre taking the
   remainder, r = floor((sqrt(1 + 12 sigma^2) - 1) / 2 + 0.5); then the
   Gaussian's formulas and kernels, so its bytes hold on every path too.
*/

/*
------------------------------------------------------------------------------
MIT License

Copyright (c) 2026 the ambshadow authors

Permission is hereby granted, free of charge, to any person obtaining a copy of
this software and associated documentation files (the "Software"), to deal in
the Software without restriction, including without limitation the rights to
use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies
of the Software, and to permit persons to whom the Software is furnished to do
so, subject to the following conditions:

The above copyright notice and this permission notice shall be included in all
copies or substantial portions of the Software.

THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER
LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE
SOFTWARE.
------------------------------------------------------------------------------
*/
