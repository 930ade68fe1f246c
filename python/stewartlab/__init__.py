"""stewartlab's Python side: analysis of results files (statistics now; the results reader and
the compiled bindings join this package).

    import stewartlab.stats as st
    st.describe(values)                    # median, IQR, 5th/95th percentiles
    st.wilson_interval(failures, runs)     # a rate with its Wilson 95 % interval
    st.paired_comparison(law, reference)   # win rate, median paired ratio, Wilcoxon p-value
    st.sensitivity(params, metric)         # Spearman and partial rank correlations, ranked
"""
