"""The learned locomotion controller (LLC).

Inference, what a deployed robot imports: `layout` (observation and action layouts),
`observe` (filling them from simulator or robot arrays), `policy` (checkpoint loading,
`LLCPolicy`, `capabilities`) and `drive` (the LLC alone in a site's twin). Training lives in
`policies.llc.training` and is never imported from here.
"""
