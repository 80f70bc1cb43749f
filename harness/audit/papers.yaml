# The audit's knowledge of the papers (traitbench audit; harness/audit.hpp):
# for each paper, which tables hold its printed figures, which per-item rows
# each figure is recomputed from and how they group, and which definitions
# to try, in the order tried. The format is described in
# harness/audit_papers.hpp. Built into the binary; a copy edited and placed
# beside the paper tables as audit.yaml replaces it.
papers:
  - paper: corn-tof
    checks:
      # Table 3 (MAPE, R^2, p, n per trait) from Table 1 (stems: one row per
      # plant and trait) and Table 2 (leaf angles: a truth column and one
      # column per method); no rows for the traits whose per-item results the
      # paper did not print.
      - summary: table3_summary
        label: "{trait}"
        printed: [published_mape_pct, published_r2, published_p, n]
        quantity: "{trait} {name}"
        rows:
          - when: {trait: "leaf_angle_{method}"}
            sheet: table2_leaf_angle
            needs: "{method}"
            columns: [truth, "{method}", "{method}_error_pct"]
          - sheet: table1_stem
            where: {trait: "{trait}"}
            columns: [truth, estimate, published_error_pct]
        without_rows: no per-item rows printed
        kinds:
          mape_pct:
            try:
              - {definition: "mape: 100*mean(|e|/truth)", term: error_pct_of_truth}
              - {definition: "100*mean(|e|/estimate)", term: error_pct_of_estimate}
              - {definition: mean of the printed per-row error_pct, term: column3,
                 explains: the printed per-row error_pct}
          r2:
            try:
              - {definition: "r2: squared Pearson r", metric: r2}
              - {definition: "r2_identity: 1 - SS_res/SS_tot about estimate = truth", metric: r2_identity}
              - {definition: "pearson_r: Pearson r, not squared", metric: pearson_r}
          p:
            try:
              - {definition: "two-sided t-test of Pearson r = 0, df = n - 2", metric: p_two_sided}
              - {definition: "one-sided t-test of Pearson r > 0, df = n - 2", metric: p_one_sided}
          n:
            try: [{definition: number of rows, count: rows}]
      # The per-row error percentages of Tables 1 and 2.
      - each_row: table1_stem
        label: (per-row error_pct)
        cells: [truth, estimate]
        figures:
          - quantity: "{trait} plant {plant} error_pct"
            family: row error_pct
            printed: published_error_pct
            try: &row_error_pct
              - {definition: "100*|e|/truth", term: error_pct_of_truth}
              - {definition: "100*|e|/estimate", term: error_pct_of_estimate}
      - each_row: table2_leaf_angle
        label: (per-row error_pct)
        columns: "{method}_error_pct"
        cells: [truth, "{method}"]
        figures:
          - quantity: "plant {plant} leaf {leaf} {method} error_pct"
            family: row error_pct
            printed: "{method}_error_pct"
            try: *row_error_pct

  - paper: corn-kinect
    checks:
      # The summary (means, mean absolute error, MAPE per stalk trait; MAPE,
      # "R^2", RMSE and accuracy for plant height and leaf area, which have no
      # rows) from Table 1.
      - summary: summary
        label: "{trait}"
        printed: ["published_*", n]
        quantity: "{trait} {name}"
        rows:
          - sheet: table1_stalk
            where: {trait: "{trait}"}
            columns: [truth, estimate, published_abs_error, published_error_pct]
        without_rows: no per-item rows printed
        otherwise: no recomputation known for this column
        kinds:
          mean_truth:
            try: [{definition: mean of the truth rows, term: column1}]
          mean_estimate:
            try: [{definition: mean of the estimate rows, term: column2}]
          mean_abs_error:
            try:
              - {definition: "mae: mean(|e|)", term: abs_error}
              - {definition: "|bias|: |mean(e)| of signed errors", term: signed_error, aggregate: abs_of_mean}
              - {definition: mean of the printed per-row abs_error, term: column3,
                 explains: the printed per-row abs_error}
          mape_pct:
            try:
              - {definition: "mape: 100*mean(|e|/truth)", term: error_pct_of_truth}
              - {definition: "100*mean(|e|/estimate)", term: error_pct_of_estimate}
              - {definition: mean of the printed per-row error_pct, term: column4,
                 explains: the printed per-row error_pct}
          r2:
            # corn-kinect defines its "R^2" as Pearson r (its eq. 5), so r comes first.
            without_rows: "no per-item rows (corn-kinect's R^2, its eq. 5, is Pearson r)"
            try:
              - {definition: "pearson_r: Pearson r, not squared", metric: pearson_r}
              - {definition: "r2: squared Pearson r", metric: r2}
              - {definition: "r2_identity: 1 - SS_res/SS_tot about estimate = truth", metric: r2_identity}
          rmse:
            try: [{definition: "rmse: sqrt(mean(e^2))", metric: rmse}]
          accuracy_pct:
            try: [{definition: 100 - mape, metric: accuracy_pct}]
            # The one figure checkable without rows: accuracy is 100 - MAPE.
            from_summary:
              cells: [published_mape_pct]
              try: [{definition: 100 - the printed MAPE, term: 100_minus_column1}]
          n:
            try: [{definition: number of rows, count: rows}]
      # Table 1's per-row errors. The explanation names the printed abs_error
      # it reuses, and says so where the row's own truth and estimate
      # contradict it.
      - each_row: table1_stalk
        label: (per-row errors)
        cells: [truth, estimate, published_abs_error]
        figures:
          - quantity: "{trait} stalk {stalk} abs_error"
            family: row abs_error
            printed: published_abs_error
            try: &abs_or_signed
              - {definition: "|estimate - truth|", term: abs_error}
              - {definition: estimate - truth (signed), term: signed_error}
          - quantity: "{trait} stalk {stalk} error_pct"
            family: row error_pct
            printed: published_error_pct
            try:
              - {definition: "100*|e|/truth", term: error_pct_of_truth}
              - {definition: "100*|e|/estimate", term: error_pct_of_estimate}
              - definition: 100*(printed abs_error)/truth
                term: column3_pct_of_truth
                explains: {printed: published_abs_error, against: abs_error}

  - paper: mvs-ornamentals
    checks:
      # Table I and II per-sample averages from their per-leaf rows.
      - summary: table1_averages
        label: "{method} {species} sample {sample} mean_laa_pct"
        printed: [published_mean_laa_pct]
        empty_cell: unreadable
        kind: sample mean_laa
        rows:
          - sheet: table1_laa
            where: {method: "{method}", species: "{species}", sample: "{sample}"}
            columns: [published_laa_pct]
            none: "no rows for {method} {species} sample {sample} mean_laa_pct"
        kinds:
          sample mean_laa:
            try: [{definition: mean of the per-leaf LAA rows, term: column1}]
      - summary: table2_averages
        label: "{species} sample {sample} {trait} mean_error_pct"
        printed: [published_mean_error_pct]
        empty_cell: unreadable
        kind: sample mean_error
        rows:
          - sheet: table2_lw_error
            where: {species: "{species}", sample: "{sample}", trait: "{trait}"}
            columns: [published_error_pct]
            none: "no rows for {species} sample {sample} {trait} mean_error_pct"
        kinds:
          sample mean_error:
            try: [{definition: mean of the per-leaf error rows, term: column1}]
      # The stated per-species figures and bounds from Tables I-III. The
      # summary's free-text note is the only place the transcription says
      # whether a figure is a bound, and over which method's rows a mean LAA
      # is taken: only these wordings are read, any other note makes the
      # figure unreadable, never a silent default.
      - summary: summary
        label: "{species} {quantity}"
        printed: [published_value]
        counts: the per-leaf tables list only the leaves measured, not the segmentation
        note:
          column: note
          wordings: {"": rounded, stated as below this bound: below, stated as no higher than this bound: at_most}
        kind: "{quantity}"
        otherwise: no recomputation known for this quantity
        kinds:
          mean_laa:
            note: "{method} over both samples"
            rows:
              - sheet: table1_laa
                where: {method: "{method}", species: "{species}"}
                columns: [published_laa_pct]
                group_by: sample
                none: "no rows for method '{method}' and {species}"
            try:
              - {definition: mean over all leaves of the samples, term: column1}
              - {definition: mean of the sample means, term: column1, aggregate: mean_of_group_means}
          mean_length_error:
            family: mean_lw_error
            rows:
              - sheet: table2_lw_error
                where: {species: "{species}", trait: leaf_length}
                columns: [published_error_pct]
                group_by: sample
                none: "no leaf_length rows for {species}"
            try: &lw_error
              - {definition: "each sample's mean (the largest of them)", term: column1, aggregate: max_of_group_means}
              - {definition: mean over all leaves of the samples, term: column1}
              - {definition: mean of the sample means, term: column1, aggregate: mean_of_group_means}
          mean_width_error:
            family: mean_lw_error
            rows:
              - sheet: table2_lw_error
                where: {species: "{species}", trait: leaf_width}
                columns: [published_error_pct]
                group_by: sample
                none: "no leaf_width rows for {species}"
            try: *lw_error
          mean_inclination_error:
            rows:
              - sheet: table3_inclination
                where: {species: "{species}"}
                columns: [truth, estimate]
                group_by: sample
                none: "no rows for {species}"
            try:
              - {definition: "mean |estimate - truth| over all leaves", term: abs_error}
              - {definition: "mean of the sample means of |estimate - truth|", term: abs_error,
                 aggregate: mean_of_group_means}
              - {definition: "mean (estimate - truth), signed, over all leaves", term: signed_error}
          max_inclination_error:
            rows:
              # "maranta_arundinacea_2": the summary names a species and its sample.
              - sheet: table3_inclination
                where: {"{species}_{sample}": "{species}"}
                columns: [truth, estimate]
                none: "no rows for {species}"
            try:
              - {definition: "largest |estimate - truth| of the sample's leaves", term: abs_error, aggregate: max}
      # Table III's per-row differences where the text kept them: an empty
      # difference cell was lost from the source, skipped, not zero.
      - each_row: table3_inclination
        label: (per-row differences)
        cells: [truth, estimate]
        figures:
          - quantity: "{species} sample {sample} leaf {leaf} difference"
            family: row difference
            printed: published_difference
            empty_cell: skip
            try: *abs_or_signed
