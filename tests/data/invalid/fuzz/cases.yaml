# Inputs the fuzzers (tests/fuzz, scripts/fuzz.sh) found crashing, hanging or blowing up formsim
# before issue 11's fixes; each is kept here so it never comes back. h5_N.h5 are the fuzz_h5
# findings h5-N: damaged run/sweep files on which libhdf5 1.10.8 itself crashes, double-frees or
# loops (now read in a child with a time limit), or whose datasets claim more bytes than the
# file holds (now refused before allocating). See docs/testing.md, "Fuzzing".
- name: h5_1_vlen_heap_crash
  copy: {"{here}/h5_1.h5": f.h5}
  args: [info, f.h5]
  expect: ["f.h5", "not a readable formsim"]
  intact: ["{tmp}/f.h5"]
- name: h5_2_series_double_free_merge
  copy: {"{here}/h5_2.h5": f.h5}
  args: [merge, f.h5, -o, out.h5]
  expect: ["f.h5", "not a readable formsim sweep file"]
  absent: ["{tmp}/out.h5"]
- name: h5_2_info_still_reads_the_table
  copy: {"{here}/h5_2.h5": f.h5}
  args: [info, f.h5]
  exit: 0
  expect: ["formsim sweep file"]
- name: h5_3_dataset_claims_2e55_elements
  copy: {"{here}/h5_3.h5": f.h5}
  args: [export, f.h5, --csv]
  # Its root header is damaged too: the attribute lookup fails before the claim is checked.
  expect: ["f.h5", "not a readable formsim sweep file"]
- name: h5_4_allocation_inside_libhdf5
  copy: {"{here}/h5_4.h5": f.h5}
  args: [info, f.h5]
  expect: ["f.h5", "not a readable formsim"]
- name: h5_5_series_header_crash_merge
  copy: {"{here}/h5_5.h5": f.h5}
  args: [merge, f.h5, -o, out.h5]
  expect: ["f.h5", "not a readable formsim sweep file"]
  absent: ["{tmp}/out.h5"]
- name: h5_6_metadata_cache_loop
  copy: {"{here}/h5_6.h5": f.h5}
  args: [info, f.h5]
  expect: ["f.h5", "no answer within"]
  timeout: 90
- name: h5_7_no_kind
  copy: {"{here}/h5_7.h5": f.h5}
  args: [info, f.h5]
  # Looking for 'kind' fails (a damaged header), which is not the same as a file without it.
  expect: ["f.h5", "not a readable formsim run or sweep file"]
# fuzz_map's map-1: a P2 header (after a comment line) of 254 x 2540254 pixels in a 294-byte
# file made readPgm reserve 1.29 GB before reading a value.
- name: map_1_p2_header_larger_than_the_file
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      # fuzz see25.inf4 2554 254 254 254 254 254 254 254 0 0 254
       254 2540254 254 0 0 254 254 254 253 254 254 0 0 0 0 0 0
  args: [validate, "{tmp}/s.yaml"]
  expect: ["s.yaml:2:", "m.pgm"]
  timeout: 30
# h5_8 ... h5_12: the fuzz_h5 findings of 21 December 2026 (scripts/fuzz.sh 300 h5, fork mode),
# each a crash inside libhdf5 (H5MM_xfree and the like) when read in-process. The command line
# reads them in a child and names the file.
- name: h5_8_libhdf5_crash_info
  copy: {"{here}/h5_8.h5": f.h5}
  args: [info, f.h5]
  expect: ["f.h5", "not a readable formsim run or sweep file"]
  intact: ["{tmp}/f.h5"]
- name: h5_8_libhdf5_crash_merge
  copy: {"{here}/h5_8.h5": f.h5}
  args: [merge, f.h5, -o, out.h5]
  expect: ["f.h5", "not a readable formsim sweep file"]
  absent: ["{tmp}/out.h5"]
- name: h5_9_libhdf5_crash_export
  copy: {"{here}/h5_9.h5": f.h5}
  args: [export, f.h5, --csv, -o, out.csv]
  expect: ["f.h5", "not a readable formsim sweep file"]
  absent: ["{tmp}/out.csv"]
- name: h5_10_metrics_links_info
  copy: {"{here}/h5_10.h5": f.h5}
  args: [info, f.h5]
  # Release builds report libhdf5's error listing /runs/metrics/solo; under ASan the child's
  # read aborts inside libhdf5 first. Either way: exit 2, naming the file.
  expect: ["f.h5", "not a readable formsim run or sweep file"]
- name: h5_11_libhdf5_crash_merge
  copy: {"{here}/h5_11.h5": f.h5}
  args: [merge, f.h5, -o, out.h5]
  expect: ["f.h5", "not a readable formsim sweep file"]
  absent: ["{tmp}/out.h5"]
- name: h5_12_libhdf5_crash_info
  copy: {"{here}/h5_12.h5": f.h5}
  args: [info, f.h5]
  expect: ["f.h5", "not a readable formsim run or sweep file"]
