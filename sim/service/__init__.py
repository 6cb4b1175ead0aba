"""The number-crunching server of 4.3.2, its client and the live control panel."""
