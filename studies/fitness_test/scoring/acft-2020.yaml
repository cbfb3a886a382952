# Six-event ACFT (2020), gender- and age-neutral scoring scale, encoded as data. Numbers only; see sources.
test: acft-2020
title: "Army Combat Fitness Test (ACFT), six-event gender- and age-neutral scoring scale"
version: "ACFT 2.0, test of record from 1 October 2020 (FM 7-22, October 2020). The six-event table is identical in the ACFT 1.0 (2019) and ACFT 3.0 (1 April 2021) sources compared; it was replaced by the age- and sex-normed ACFT scales of 1 April 2022."
sources:
  - "U.S. Army, ACFT scoring scale (single gender- and age-neutral table) of the six-event ACFT that became the test of record on 1 October 2020 (ACFT 2.0; FM 7-22, Holistic Health and Fitness, October 2020, chapter on the ACFT). Neither FM 7-22 nor the Army's scoring-scale PDF could be opened here; the numbers come from the calculator data files below, which agree with each other."
  - "github.com/khaptonstall/ACFTCalculator, ACFTCalculator/Sources/ACFTCalculator/Resources/ACFTScoringStandards.csv (commit 5f2c0fa09300ab1b43ea4f3282810fb54d6f492d, 2021-11-07) - full table incl. LTK and PLK; primary file encoded."
  - "github.com/jamesllarimer/ACFT-APP, public/excel/ACFT.csv (commit fa140c2e93ad8490f04af4b2555c99d85a49e2d8, 2019-10-30) - ACFT 1.0 table (MDL, SPT, HRP, SDC, LTK, 2MR)."
  - "github.com/james479/ACFTCalculator, ACFTCalculator/ACFTCalculator/js/EventTables.js (commit f9cc69ac602030fa78fb3ea874854208c4928601, 2021-01-31, i.e. during the ACFT 2.0 period) - MDL, SPT, HRP, SDC, LTK, 2MR."
  - "github.com/peoplecure/ACFT, js/acft.js (commit fc8d3d2af6ec3a02374f6e40efe6a8c0c02d2b56, 2021-08-08, ACFT 3.0 period) - thresholds for all six events and the plank."
  - "github.com/aanand3/acftcalc, src/Reference/*Data.txt (commit 3425f35, 2021-05-03) and github.com/foshesco/acft-grader-app components/events/*.js (2019-2020) - partial tables, MOS-category thresholds."
  - "'Scoring for the 6 ACFT Events', Dummies.com (from ACFT For Dummies, updated 2023-08-14), https://dummies.com/article/academics-the-arts/study-skills-test-prep/armed-services/scoring-for-the-6-acft-events-283745 - physical demand categories Moderate (Gold) 60 / Significant (Gray) 65 / Heavy (Black) 70 points per event with their raw minima; in FY2021 only the Gold standard is required regardless of MOS."
  - "Military.com, 'Army Makes 2-Minute Plank a Permanent Leg Tuck Alternative for ACFT', 2021-03-22 (https://www.military.com/daily-news/2021/03/22/army-makes-2-minute-plank-permanent-leg-tuck-alternative-acft.html) - ACFT 3.0 from 1 Apr 2021: 60 points in each event, 360 total, still age- and gender-neutral."
  - "U.S. Army, ACFT media round table (https://www.army.mil/article/254944, published 2022-03-23): from 1 April 2022 the ACFT moved to age- and sex-normed scales, ending this table's use."
  - "Army News Service, 'ACFT 3.0: Exploring a more inclusive scoring assessment, planks stay', 2021-03-22 (https://vt.public.ng.mil/News/Article/2546696/) - ACFT 3.0 adds the plank as a fully graded (100-point) substitute for the leg tuck; Military Times 2020-06-15 (https://militarytimes.com/news/your-army/2020/06/15/soldiers-can-substitute-a-two-minute-plank-after-attempting-the-leg-tuck-on-acft) - in ACFT 2.0 the plank was a substitute only after attempting the leg tuck."
cross_checked: "Compared programmatically, row by row. khaptonstall (2021) and jamesllarimer (2019-2020) agree exactly on all printed rows of MDL (27), SPT (53), HRP (51), SDC (76), LTK (21) and 2MR (101). james479 (Jan 2021) agrees on MDL, SPT, HRP, SDC, LTK and on 2MR rows 100-14. peoplecure (Aug 2021) agrees on every row of all six events and on all 43 plank rows (its code has no explicit 0-point rows). aanand3 agrees on SDC and 2MR (all rows) and MDL/SPT/HRP rows 100-50. foshesco (2019) agrees on the MDL and LTK maps. The brief's anchors all hold: 60 points = 140 lb, 4.5 m, 10 reps, 3:00, 21:00; 100 points = 340 lb, 12.5 m, 60 reps, 13:30 (SDC 100 = 1:33). The Dummies tier minima (65 points = 180 lb, 6.5 m, 20, 2:30, 3 LTK, 19:00; 70 points = 200 lb, 8.0 m, 30, 2:10, 5 LTK, 18:00) match the table; ACFT For Dummies also gives 65 = 19:00 and 70 = 18:00 for the run."
disagreements:
  - "james479/ACFTCalculator 2MR rows 13-0 are one minute faster than all other sources (e.g. 13 points = 21:24 vs 22:24, 0 = 21:48 vs 22:48) - an evident typo (the run would no longer be monotone). Other sources used."
  - "aanand3/acftcalc leg tuck: 1 rep = 61 and 2 reps = 63 points; khaptonstall, jamesllarimer, james479, peoplecure and foshesco all give 1 rep = 60 and 2 reps = 62. Majority used. aanand3 also omits the rows below 50 points."
  - "calculatorlib.com (ACFT plank calculator) uses a linear model with 0:40 = 60 and 3:35 = 100 points; that matches neither this table nor any printed row set and is not used. Press reports call the plank a '2-minute plank'; the table's 60-point time is 2:09."
units:
  deadlift: lb
  power_throw: m
  hand_release_push_ups: repetitions
  sprint_drag_carry: s
  leg_tuck: repetitions
  plank: s
  two_mile_run: s
better:
  deadlift: higher
  power_throw: higher
  hand_release_push_ups: higher
  sprint_drag_carry: lower
  leg_tuck: higher
  plank: higher
  two_mile_run: lower
row_rule: "Each [points, raw] row gives the raw result needed for those points; a result between rows scores the best row it meets or beats (no interpolation). Point values without a printed raw entry are omitted."
standards:
  general:
    minimum_event_points: 60
    minimum_total_points: 360     # = 6 x 60; stated for ACFT 3.0 by Military.com (2021-03-22); no separate total rule found for 2.0
    scales: [{sex: any, age: [17, 200]}]
    note: "Same table for every soldier (no sex or age norming). In FY2021 (the ACFT 2.0 year) every soldier had to meet only the Moderate (Gold) standard, whatever the MOS (Dummies)."
  physical_demand_categories:    # MOS categories of the original ACFT design; per-event minima only
    moderate_gold:      {minimum_event_points: 60}
    significant_gray:   {minimum_event_points: 65}
    heavy_black:        {minimum_event_points: 70}
    note: "Per Dummies, enforcement of Gray and Black was deferred (FY2021 Gold only); ACFT 3.0 (1 Apr 2021) kept one 60-point-per-event baseline for all (Military.com)."
scales:
  - sex: any
    age: [17, 200]
    version: "ACFT 2.0 (October 2020) six events"
    events:
      deadlift: [[100, 340], [97, 330], [94, 320], [92, 310], [90, 300], [88, 290], [86, 280], [84, 270], [82, 260], [80, 250], [78, 240], [76, 230], [74, 220], [72, 210], [70, 200], [68, 190], [65, 180], [64, 170], [63, 160], [62, 150], [60, 140], [50, 130], [40, 120], [30, 110], [20, 100], [10, 90], [0, 80]]
      power_throw: [[100, 12.5], [99, 12.4], [98, 12.2], [97, 12.1], [96, 11.9], [95, 11.8], [94, 11.6], [93, 11.5], [92, 11.3], [91, 11.2], [90, 11.0], [89, 10.9], [88, 10.7], [87, 10.6], [86, 10.4], [85, 10.3], [84, 10.1], [83, 10.0], [82, 9.8], [81, 9.7], [80, 9.5], [79, 9.4], [78, 9.2], [77, 9.1], [76, 8.9], [75, 8.8], [74, 8.6], [73, 8.5], [72, 8.3], [71, 8.2], [70, 8.0], [69, 7.8], [68, 7.5], [67, 7.1], [66, 6.8], [65, 6.5], [64, 6.2], [63, 5.8], [62, 5.4], [61, 4.9], [60, 4.5], [55, 4.4], [50, 4.3], [45, 4.2], [40, 4.1], [35, 4.0], [30, 3.9], [25, 3.8], [20, 3.7], [15, 3.6], [10, 3.5], [5, 3.4], [0, 3.3]]
      hand_release_push_ups: [[100, 60], [99, 59], [98, 58], [97, 57], [96, 56], [95, 55], [94, 54], [93, 53], [92, 52], [91, 51], [90, 50], [89, 49], [88, 48], [87, 47], [86, 46], [85, 45], [84, 44], [83, 43], [82, 42], [81, 41], [80, 40], [79, 39], [78, 38], [77, 37], [76, 36], [75, 35], [74, 34], [73, 33], [72, 32], [71, 31], [70, 30], [69, 28], [68, 26], [67, 24], [66, 22], [65, 20], [64, 18], [63, 16], [62, 14], [61, 12], [60, 10], [55, 9], [50, 8], [45, 7], [40, 6], [35, 5], [30, 4], [25, 3], [20, 2], [15, 1], [0, 0]]
      sprint_drag_carry: [[100, 93], [99, 96], [98, 99], [97, 101], [96, 103], [95, 105], [94, 106], [93, 107], [92, 108], [91, 109], [90, 110], [89, 111], [88, 112], [87, 113], [86, 114], [85, 115], [84, 116], [83, 117], [82, 118], [81, 119], [80, 120], [79, 121], [78, 122], [77, 123], [76, 124], [75, 125], [74, 126], [73, 127], [72, 128], [71, 129], [70, 130], [69, 134], [68, 138], [67, 142], [66, 146], [65, 150], [64, 155], [63, 160], [62, 165], [61, 170], [60, 180], [59, 181], [58, 182], [57, 183], [56, 184], [55, 185], [54, 186], [53, 187], [52, 188], [51, 189], [50, 190], [48, 191], [46, 192], [44, 193], [42, 194], [40, 195], [38, 196], [36, 197], [34, 198], [32, 199], [30, 200], [28, 201], [26, 202], [24, 203], [22, 204], [20, 205], [18, 206], [16, 207], [14, 208], [12, 209], [10, 210], [8, 211], [6, 212], [4, 213], [2, 214], [0, 215]]
      leg_tuck: [[100, 20], [98, 19], [96, 18], [94, 17], [92, 16], [90, 15], [88, 14], [86, 13], [84, 12], [82, 11], [80, 10], [78, 9], [76, 8], [74, 7], [72, 6], [70, 5], [68, 4], [65, 3], [62, 2], [60, 1], [0, 0]]
      two_mile_run: [[100, 810], [99, 819], [98, 828], [97, 837], [96, 846], [95, 855], [94, 864], [93, 873], [92, 882], [91, 891], [90, 900], [89, 909], [88, 918], [87, 927], [86, 936], [85, 945], [84, 954], [83, 963], [82, 972], [81, 981], [80, 990], [79, 999], [78, 1008], [77, 1017], [76, 1026], [75, 1035], [74, 1044], [73, 1053], [72, 1062], [71, 1071], [70, 1080], [69, 1092], [68, 1104], [67, 1116], [66, 1128], [65, 1140], [64, 1164], [63, 1188], [62, 1212], [61, 1236], [60, 1260], [59, 1261], [58, 1263], [57, 1265], [56, 1267], [55, 1269], [54, 1270], [53, 1272], [52, 1274], [51, 1276], [50, 1278], [49, 1279], [48, 1281], [47, 1283], [46, 1285], [45, 1287], [44, 1288], [43, 1290], [42, 1292], [41, 1294], [40, 1296], [39, 1297], [38, 1299], [37, 1301], [36, 1303], [35, 1305], [34, 1306], [33, 1308], [32, 1310], [31, 1312], [30, 1314], [29, 1315], [28, 1317], [27, 1319], [26, 1321], [25, 1323], [24, 1324], [23, 1326], [22, 1328], [21, 1330], [20, 1332], [19, 1333], [18, 1335], [17, 1337], [16, 1339], [15, 1341], [14, 1342], [13, 1344], [12, 1346], [11, 1348], [10, 1350], [9, 1351], [8, 1353], [7, 1355], [6, 1357], [5, 1359], [4, 1360], [3, 1362], [2, 1364], [1, 1366], [0, 1368]]
  - sex: any
    age: [17, 200]
    version: "ACFT 3.0 (from 1 April 2021) plank, graded 0-100 as an alternative to the leg tuck; not confirmed for the October 2020 version (see missing)"
    events:
      plank: [[100, 260], [99, 257], [98, 254], [97, 251], [96, 247], [95, 244], [94, 241], [93, 238], [92, 234], [91, 231], [90, 228], [89, 224], [88, 221], [87, 218], [86, 215], [85, 211], [84, 208], [83, 205], [82, 201], [81, 198], [80, 195], [79, 192], [78, 188], [77, 185], [76, 182], [75, 178], [74, 175], [73, 172], [72, 169], [71, 165], [70, 162], [69, 159], [68, 155], [67, 152], [66, 149], [65, 146], [64, 142], [63, 139], [62, 136], [61, 132], [60, 129], [59, 126], [58, 123]]
missing:
  - "Plank as scored in the October 2020 (ACFT 2.0) version: not confirmed. In ACFT 2.0 the plank was a substitute allowed only after attempting the leg tuck (Military Times, June 2020), and the Army News Service (March 2021) describes the plank's 100-point grading as an ACFT 3.0 change. The 100-point plank table found (4:20 = 100, 2:09 = 60; khaptonstall and peoplecure agree on all 43 rows) is therefore encoded in a separate scale entry labelled ACFT 3.0 (from 1 April 2021), not in the 2020 six-event scale."
  - "Total-score requirements for the Gray (Significant) and Black (Heavy) physical demand categories: not found in a reliable source; only their per-event minima (65 and 70 points) are encoded."
  - "Alternate aerobic events (row, bike, swim; Go/No-Go) not encoded."
