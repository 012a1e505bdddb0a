# Every program's command line follows one convention (cli/cli.hpp, on
# CLI11): --version, --help with each option's default and allowed values,
# --opt=value as well as --opt value, and a usage error that names the
# option and the value, with exit status 2. One check per row: PROGRAM, the
# expected exit status, a regex on the output, the arguments.
set(cli_data ${PROJECT_SOURCE_DIR}/tests/raytracer/data)
set(cli_out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${cli_out})
function(cli_test program name rc match)
  list(JOIN ARGN "|" args)
  add_test(NAME cli.${program}.${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${program}> "-DARGS=${args}" -DRC=${rc} "-DMATCH=${match}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
  set_tests_properties(cli.${program}.${name} PROPERTIES LABELS cli)
endfunction()
# --version and --help for every program.
# rtview and gaigen-ui parse their command line before they open a window:
# these checks need no display.
foreach(program gaigen raytrace rt-3dla-double imgdiff figure4 accuracy record_rays embree_compare rtview gaigen-ui
        make_textures stability)
  cli_test(${program} version 0 "^${program} ${PROJECT_VERSION}\n$" --version)
  cli_test(${program} help 0 "Usage: ${program} .*--version" --help)
  cli_test(${program} unknown_option 2 "^${program}: error: unknown option '--colour'\nRun '${program} --help'" --colour)
endforeach()

set(spec ${PROJECT_SOURCE_DIR}/algebras/e3ga.gaspec)
cli_test(gaigen help_values 0 "--float TYPE:{double,float}" --help)
cli_test(gaigen float_equals 0 "float types: float\n" ${spec} --float=float --summary)
cli_test(gaigen float_bad 2 "gaigen: error: --float: half not in {double,float}" ${spec} --float half --summary)
cli_test(gaigen out_missing_value 2 "gaigen: error: --out: missing value" ${spec} --out)
cli_test(gaigen only_used_bare 2 "--only-used needs at least one profile" ${spec} --only-used --summary)

cli_test(raytrace help_values 0 "--precision double\\|float=double, or the only one built.*this build's features" --help)
cli_test(raytrace equals_form 0 "model +3dla" --scene=${cli_data}/small.scene --model=3dla --size=16x12
         --out=${cli_out}/equals.png --quiet)
cli_test(raytrace depth_malformed 2 "raytrace: error: --depth: malformed number 'x'" --scene=${cli_data}/small.scene
         --model 3dla --out ${cli_out}/x.png --depth=x)
# The registry's model names, as the programs list them.
get_property(cli_models GLOBAL PROPERTY RT_MODELS)
list(JOIN cli_models "\\|" cli_models_bar)
list(JOIN cli_models "," cli_models_comma)
cli_test(rt-3dla-double help_values 0 "--model ${cli_models_bar}=3dla \\(this executable's only model\\)" --help)
# A malformed value as long as a command line takes is named, not a crash.
string(REPEAT "x" 100000 cli_long)
cli_test(raytrace long_malformed_value 2 "^raytrace: error: --min-seconds: malformed value 'x+'\nRun 'raytrace --help'"
         --scene=${cli_data}/small.scene --min-seconds ${cli_long})
cli_test(raytrace list_configs 0 "^3dla-double\n3dla-float\n" --list-configs)
cli_test(raytrace list_configs_json 0 "\"name\": \"3dla-double\"" --list-configs --json)
cli_test(raytrace list_configs_alone 2 "raytrace: error: --list-configs takes no other option but --json" --list-configs
         --model 3dla)
cli_test(raytrace json_alone 2 "raytrace: error: --json: only with --list-configs" --json)
cli_test(imgdiff help_values 0 "--gain K=16 .*K > 0" --help)
cli_test(imgdiff one_image 2 "imgdiff: error: A.png B.png: " a.png)
cli_test(imgdiff gain_bad 2 "imgdiff: error: --gain: must be a number > 0, got '-1'" a.png b.png --diff d.png --gain=-1)
cli_test(figure4 help_values 0 "--runs N=5 .*N >= 1" --help)
cli_test(figure4 runs_zero 2 "figure4: error: --runs: must be an integer >= 1, got '0'" --runs=0)
cli_test(accuracy runs_zero 2 "accuracy: error: --runs: expected a positive integer, got '0'" --runs=0)
cli_test(record_rays scene_required 2 "record_rays: error: --scene is required" --out x.rays)
cli_test(record_rays depth_bad 2 "record_rays: error: --depth: must be an integer >= 0, got 'x'" --scene s --out x.rays --depth x)
cli_test(record_rays size_bad 2 "record_rays: error: --size: expected WxH, got '3'" --scene s --out x.rays --size=3)
cli_test(embree_compare passes_zero 2 "embree_compare: error: --passes: must be an integer >= 1, got '0'" --rays r --scene s --passes 0)
cli_test(embree_compare models_equals 2 "embree_compare: error: --examples: must be an integer >= 0, got '-1'" --rays=r --scene=s
         --models=3dla --examples=-1)
cli_test(rtview help_values 0 "--model M:\\{${cli_models_comma}\\}=the window's" --help)
cli_test(rtview model_bad 2 "rtview: error: --model: 5dla not in \\{${cli_models_comma}\\}" --model=5dla)
cli_test(rtview depth_bad 2 "rtview: error: --depth: must be an integer in 0..64, got '65'" --depth 65)
cli_test(rtview size_bad 2 "rtview: error: --size: expected WxH, got '3'" --size=3)
cli_test(rtview two_scenes 2 "rtview: error: unexpected argument 'b.scene'" a.scene b.scene)
cli_test(gaigen-ui out_missing_value 2 "gaigen-ui: error: --out: missing value" --out)
cli_test(make_textures out_required 2 "make_textures: error: --out is required" --size 4)
cli_test(make_textures size_bad 2 "make_textures: error: --size: must be an integer in 1..8192, got '0'" --out ${cli_out} --size=0)
cli_test(stability help_values 0 "--threads N=2 .*1..64" --help)
cli_test(stability threads_bad 2 "stability: error: --threads: must be an integer in 1..64, got '0'" --threads=0)
cli_test(stability configs_bad 2 "stability: error: --configs: unknown configuration 'x' \\(see --list\\)" --configs x)
cli_test(stability markdown_dir 2 "stability: error: --markdown: directory '${cli_out}/no' does not exist" --no-sweeps
         --markdown ${cli_out}/no/s.md)
