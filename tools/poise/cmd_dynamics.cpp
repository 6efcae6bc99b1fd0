// `poise dynamics`: placeholder
