// Campaigns (swarmsim campaign): many scenes x planners x planning seeds, each job planned, and
// flown or validated, with results appended per job so that a campaign killed at any moment
// resumes where it stopped (docs/campaigns.md). One job = (scene, planner, planning seed); a
// job's outcome depends on those alone: results are the same, every column but the timings,
// for any number of ranks and threads.
//
// The stages, each in its own file, the data walking one way:
//   campaign_spec       the campaign file read and checked (CampaignSpec)
//   campaign_jobs       its scenes read or generated, and its jobs (CampaignScene, CampaignJob)
//   campaign_time_left  the progress line's estimate (TimeLeft)
//   campaign_run        one job run: plan, fly or validate (JobOutcome with its rows)
//   campaign_results    results.csv's columns, one table for header, writer and reader
//   campaign_readback   results.csv rows back into jobs; campaign_tally adds them up
//   campaign_summary    summary.md
//   campaign_figures    success_vs_drones.png, plan_time_vs_drones.png
//   campaign_store      DIR: identity, the append-only job log, resuming
// This header includes the first eight, for the command and the tests.
#pragma once

#include "experiment/campaign_figures.h"
#include "experiment/campaign_jobs.h"
#include "experiment/campaign_results.h"
#include "experiment/campaign_run.h"
#include "experiment/campaign_spec.h"
#include "experiment/campaign_summary.h"
#include "experiment/campaign_time_left.h"
