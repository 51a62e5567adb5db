# plugins: see docs/ (filled by the component-framework and plugin issues)
